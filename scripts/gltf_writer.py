"""What dimple's glTF-writing scripts share: one binary buffer, its views
and accessors, and writing the document as .glb or as .gltf with the buffer
embedded. Nothing but the Python 3 standard library."""
import base64
import json
import struct
import sys
from array import array

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
FLOAT, UNSIGNED_SHORT, UNSIGNED_INT = 5126, 5123, 5125


class Builder:
    """Buffer views and accessors of one buffer, in the order they are added."""

    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def view(self, payload, target=None):
        """A buffer view of raw bytes (an image) or of an array('f'/'H'/'I')."""
        while len(self.data) % 4:
            self.data.append(0)
        if isinstance(payload, array):
            if sys.byteorder != "little":
                payload = array(payload.typecode, payload)
                payload.byteswap()
            payload = payload.tobytes()
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if target is not None:
            view["target"] = target
        self.data += payload
        self.views.append(view)
        return len(self.views) - 1

    def accessor(self, arr, type_, bounds=False):
        """An accessor over a new view of arr; POSITION needs its bounds."""
        width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[type_]
        index = arr.typecode in "HI"
        a = {"bufferView": self.view(arr, ELEMENT_ARRAY_BUFFER if index else ARRAY_BUFFER),
             "componentType": {"f": FLOAT, "H": UNSIGNED_SHORT, "I": UNSIGNED_INT}[arr.typecode],
             "count": len(arr) // width, "type": type_}
        if bounds:
            a["min"] = [min(arr[k::width]) for k in range(width)]
            a["max"] = [max(arr[k::width]) for k in range(width)]
        self.accessors.append(a)
        return len(self.accessors) - 1

    def indices(self, idx):
        """Triangle indices, 16-bit where they fit."""
        return self.accessor(array("H", idx) if max(idx) <= 65535 else array("I", idx), "SCALAR")


def encode(doc, builder, path):
    """The document's bytes for path: a GLB for .glb (any case), else a
    .gltf with its buffer as a data: URI."""
    doc = dict(doc, bufferViews=builder.views, accessors=builder.accessors)
    data = bytes(builder.data)
    if path.lower().endswith(".glb"):
        doc["buffers"] = [{"byteLength": len(data)}]
        text = json.dumps(doc, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
        data += b"\0" * (-len(data) % 4)
        length = 12 + 8 + len(text) + 8 + len(data)
        return (struct.pack("<4sII", b"glTF", 2, length) + struct.pack("<II", len(text), 0x4E4F534A) + text +
                struct.pack("<II", len(data), 0x004E4942) + data)
    doc["buffers"] = [{"byteLength": len(data),
                       "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}]
    return json.dumps(doc, separators=(",", ":")).encode()
