// glTF from arbitrary bytes, read both as a .glb and as a .gltf: every input
// must come back as an asset or an Error, never a crash, a hang or a
// sanitizer report. No folder is given, so any URI naming a file is refused
// and nothing outside the input is ever read.

#include "scene/gltf_file.h"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Small limits: a valid header may declare legitimate sizes that would
    // trip -rss_limit_mb, which is not a bug.
    dimple::GltfLimits limits;
    limits.maxBytes = 1u << 20;
    limits.maxImageDimension = 2048;
    limits.maxImagePixels = 1u << 20;
    limits.maxAccessorElements = 1u << 16;
    const std::span bytes(data, size);
    (void)dimple::decodeGltf(bytes, dimple::GltfFormat::Binary, "fuzz.glb", "", limits);
    (void)dimple::decodeGltf(bytes, dimple::GltfFormat::Json, "fuzz.gltf", "", limits);
    return 0;
}
