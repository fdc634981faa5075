// Broken glTF files: each is refused with one line "FILE: WHERE: WHAT" that
// names the place in the file, never a crash, and never a read outside the
// asset's folder.

#include "scene/gltf_file.h"
#include "scene/png_image.h"
#include "support/gltf_builder.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace dimple {
namespace {

using test::GltfBuilder;
using json = nlohmann::json;

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

struct Refusal {
    std::string path, message;
};

// The error for the builder's file written as `name` in a fresh folder.
Refusal refusal(const GltfBuilder& b, const std::string& name, const test::TempDir& dir) {
    const std::string path = dir.file(name);
    b.write(path, name.ends_with(".glb"));
    Result<GltfAsset> asset = loadGltf(path);
    EXPECT_FALSE(asset.ok()) << name << " loaded";
    return {path, asset ? "" : asset.error().message};
}

Refusal refusalOfBytes(const std::vector<std::uint8_t>& bytes, const std::string& name, const test::TempDir& dir) {
    const std::string path = dir.file(name);
    test::writeBytes(path, bytes);
    Result<GltfAsset> asset = loadGltf(path);
    EXPECT_FALSE(asset.ok()) << name << " loaded";
    return {path, asset ? "" : asset.error().message};
}

// "FILE: WHERE: ..." with WHAT containing `what`.
void expectRefused(const Refusal& r, const std::string& where, const std::string& what) {
    EXPECT_EQ(r.message.rfind(r.path + ": " + where + ": ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find(what), std::string::npos) << r.message;
    EXPECT_EQ(r.message.find('\n'), std::string::npos) << "one line: " << r.message;
}

GltfBuilder oneTriangle() {
    GltfBuilder b;
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions(kTriangle)}})}});
    return b;
}

TEST(GltfErrors, MalformedJsonNamesLineAndColumn) {
    test::TempDir dir;
    const std::string text = "{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [,]\n}";
    expectRefused(refusalOfBytes({text.begin(), text.end()}, "broken.gltf", dir), "line 3, column 13", "syntax error");
}

TEST(GltfErrors, GlbWithBadMagicLengthOrTruncatedChunk) {
    test::TempDir dir;
    const std::vector<std::uint8_t> good = oneTriangle().glb();
    std::vector<std::uint8_t> magic = good;
    magic[0] = 'x';
    expectRefused(refusalOfBytes(magic, "magic.glb", dir), "GLB", "bad magic");
    std::vector<std::uint8_t> length = good;
    length[8] += 4;
    expectRefused(refusalOfBytes(length, "length.glb", dir), "GLB", "header gives a length of");
    // The file and its header agree on a length, but the BIN chunk claims more than is left.
    std::vector<std::uint8_t> chunk(good.begin(), good.end() - 8);
    chunk[8] = std::uint8_t(chunk.size());
    chunk[9] = std::uint8_t(chunk.size() >> 8);
    expectRefused(refusalOfBytes(chunk, "chunk.glb", dir), "GLB", "only");
    Result<GltfAsset> fine = decodeGltf(good, GltfFormat::Binary, "good.glb", "");
    EXPECT_TRUE(fine.ok()) << "the unbroken file loads: " << fine.error().message;
}

TEST(GltfErrors, AccessorReachingPastItsBufferView) {
    test::TempDir dir;
    GltfBuilder b = oneTriangle();
    b.json["accessors"][0]["count"] = 4;
    expectRefused(refusal(b, "accessor.gltf", dir), "meshes[0].primitives[0].attributes.POSITION",
                  "accessors[0]: 4 elements of 12 bytes from byte 0 reach past the end of the bufferView (36 bytes)");
}

TEST(GltfErrors, BufferViewReachingPastItsBuffer) {
    test::TempDir dir;
    GltfBuilder b = oneTriangle();
    b.json["bufferViews"][0]["byteOffset"] = 8;
    expectRefused(refusal(b, "view.glb", dir), "bufferViews[0]", "reach past the end of buffers[0] (36 bytes)");
}

TEST(GltfErrors, IndexAtTheVertexCount) {
    test::TempDir dir;
    GltfBuilder b;
    const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 3}, "SCALAR", test::kGlUnsignedShort);
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions(kTriangle)}}, indices)}});
    expectRefused(refusal(b, "index.gltf", dir), "meshes[0].primitives[0].indices",
                  "element 2 is 3, at or past the 3 vertices");
}

TEST(GltfErrors, NonFinitePosition) {
    test::TempDir dir;
    GltfBuilder b;
    b.addRootNode({{"mesh", b.addMesh({{"POSITION", b.addPositions({0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0,
                                                                    0, 0, 1, 0})}})}});
    expectRefused(refusal(b, "nan.gltf", dir), "meshes[0].primitives[0].attributes.POSITION",
                  "element 1 is not a finite point");
}

TEST(GltfErrors, MissingBufferOrImageFile) {
    test::TempDir dir;
    const GltfBuilder b = oneTriangle();
    const std::string text = b.gltfText("absent.bin");
    expectRefused(refusalOfBytes({text.begin(), text.end()}, "buffer.gltf", dir), "buffers[0].uri", "No such file");
    GltfBuilder withImage = oneTriangle();
    withImage.json["images"] = {{{"uri", "absent.png"}}};
    expectRefused(refusal(withImage, "image.gltf", dir), "images[0].uri", "No such file");
}

// A .gltf in `dir` whose buffer is the file `uri`.
Refusal refusalOfUri(const std::string& uri, const test::TempDir& dir) {
    const GltfBuilder b = oneTriangle();
    const std::string text = b.gltfText(uri);
    return refusalOfBytes({text.begin(), text.end()}, "asset.gltf", dir);
}

TEST(GltfErrors, UriOutsideTheFolderIsRefusedUnread) {
    test::TempDir outer;
    std::filesystem::create_directory(outer.file("asset"));
    const GltfBuilder b = oneTriangle();
    test::writeBytes(outer.file("outside.bin"), b.bin); // a file that is there: only the path refuses it
    test::writeBytes(outer.file("asset/inside.bin"), b.bin);
    const auto load = [&](const std::string& uri) {
        const std::string text = b.gltfText(uri), path = outer.file("asset/scene.gltf");
        test::writeBytes(path, {text.begin(), text.end()});
        Result<GltfAsset> asset = loadGltf(path);
        return Refusal{path, asset ? "" : asset.error().message};
    };
    EXPECT_EQ(load("inside.bin").message, "") << "the file inside the folder is read";
    expectRefused(load("../outside.bin"), "buffers[0].uri", "leads out of the asset's folder");
    expectRefused(load("sub/%2E%2E/../outside.bin"), "buffers[0].uri", "leads out of the asset's folder");
    expectRefused(load(outer.file("outside.bin")), "buffers[0].uri", "is absolute");
    expectRefused(load("file:///etc/passwd"), "buffers[0].uri", "not a relative path");
    std::filesystem::create_symlink(outer.file("outside.bin"), outer.file("asset/link.bin"));
    expectRefused(load("link.bin"), "buffers[0].uri", "through a symbolic link");
}

TEST(GltfErrors, UriNamingADeviceOrFifoIsRefused) {
    test::TempDir dir;
    std::filesystem::create_symlink("/dev/zero", dir.file("zero.bin"));
    expectRefused(refusalOfUri("zero.bin", dir), "buffers[0].uri", "is a device, not a file");
    ASSERT_EQ(::mkfifo(dir.file("pipe.bin").c_str(), 0600), 0);
    expectRefused(refusalOfUri("pipe.bin", dir), "buffers[0].uri", "is a FIFO, not a file");
}

TEST(GltfErrors, ImageDeclaringATooLargeSize) {
    test::TempDir dir;
    Image16 tiny;
    tiny.width = tiny.height = 1;
    tiny.channels = 3;
    tiny.pixels = {0, 0, 0};
    std::vector<std::uint8_t> png = encodePng(tiny, 8);
    // IHDR's width and height (bytes 16..23, big-endian) now say 100000 x 100000.
    for (const int at : {16, 20}) {
        png[std::size_t(at)] = 0;
        png[std::size_t(at) + 1] = 0x01;
        png[std::size_t(at) + 2] = 0x86;
        png[std::size_t(at) + 3] = 0xA0;
    }
    GltfBuilder b = oneTriangle();
    b.json["images"] = {{{"bufferView", b.addView(png)}, {"mimeType", "image/png"}}};
    expectRefused(refusal(b, "huge.glb", dir), "images[0]",
                  "image is 100000x100000 pixels; the largest allowed is 16384 on a side");
}

TEST(GltfErrors, UnsupportedRequiredExtensionIsNamed) {
    test::TempDir dir;
    GltfBuilder b = oneTriangle();
    b.json["extensionsUsed"] = {"KHR_materials_unlit", "KHR_draco_mesh_compression"};
    b.json["extensionsRequired"] = {"KHR_materials_unlit", "KHR_draco_mesh_compression"};
    expectRefused(refusal(b, "draco.gltf", dir), "extensionsRequired[1]",
                  "KHR_draco_mesh_compression is not supported");
    b.json["extensionsRequired"] = {"KHR_materials_unlit"};
    b.write(dir.file("unlit.gltf"), false);
    EXPECT_TRUE(loadGltf(dir.file("unlit.gltf")).ok()) << "a supported one may be required";
}

TEST(GltfErrors, NodeCycleIsRefused) {
    test::TempDir dir;
    GltfBuilder b = oneTriangle();
    b.json["nodes"][0]["children"] = {0};
    expectRefused(refusal(b, "cycle.gltf", dir), "nodes[0]", "placed twice");
}

} // namespace
} // namespace dimple
