#pragma once
// What dimple checks in a glTF file before tinygltf reads it. tinygltf
// trusts a GLB's framing and a bufferView's range more than a file from
// anywhere deserves, and it would open whatever path a URI spells; so the
// framing, the ranges and the files the JSON names are checked, and those
// files read, here. tinygltf is then handed only what passed.

#include "core/result.h"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace dimple {

// A .glb split into its chunks, or a .gltf as it is.
struct GltfContainer {
    std::string_view json;
    std::span<const std::uint8_t> bin; // the GLB's BIN chunk; empty when it has none, and for .gltf
    std::span<const std::uint8_t> glb; // the GLB's bytes, up to the length its header gives; empty for .gltf
};

// Errors read "GLB: what is wrong" (bad magic, version, length, chunks).
Result<GltfContainer> splitGlb(std::span<const std::uint8_t> bytes);

// The external files the JSON names, read, by URI with its %-escapes decoded
// as tinygltf decodes them ('+' too), so the callbacks can find them by the
// name tinygltf asks for.
using GltfFiles = std::map<std::string, std::vector<std::uint8_t>>;

// Parses the JSON to check it, and reads each buffer's and image's file
// through the bounded reader. A URI is read only as a path inside `folder`:
// not absolute, no "..", not through a link that leads out, a regular file
// (not a device, FIFO or directory). An empty `folder` refuses every file:
// data: URIs and the GLB's BIN chunk still work. `maxBytes` bounds all the
// files together. Errors read "WHERE: what is wrong", WHERE a JSON path
// such as "buffers[1].uri", or "line L, column C" for broken JSON.
Result<GltfFiles> preflightGltf(const GltfContainer& container, const std::string& folder, std::uint64_t maxBytes);

// The extensions dimple reads; one in extensionsRequired that is not here is refused.
inline constexpr std::string_view kGltfSupportedExtensions[] = {"KHR_lights_punctual", "KHR_materials_unlit",
                                                                "KHR_texture_transform"};

} // namespace dimple
