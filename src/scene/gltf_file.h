#pragma once
// glTF 2.0 files (.gltf with its buffers and images, or .glb) read into a
// GltfAsset. Every mistake in a file comes back as one Error line,
// "FILE: WHERE: WHAT", WHERE a JSON path such as "accessors[3]" or
// "meshes[0].primitives[1].indices" (or "GLB", or a line and column).
// Files the asset names are read only from inside its folder; see
// preflightGltf for what is refused.

#include "core/result.h"
#include "scene/gltf_asset.h"

#include <cstdint>
#include <span>
#include <string>

namespace dimple {

struct GltfLimits {
    // All the bytes one asset reads: the file and every buffer and image
    // file it names. tinygltf takes a GLB's length as 32 bits, hence < 4 GiB.
    std::uint64_t maxBytes = 2ull << 30;
    int maxImageDimension = 16384;
    std::uint64_t maxImagePixels = 64ull << 20;
    // Per accessor: one without a bufferView (all zeros, perhaps made sparse)
    // declares its count for free.
    std::uint64_t maxAccessorElements = 1ull << 26;
};

enum class GltfFormat { Json, Binary };

// .glb (any case) is read as binary, anything else as JSON.
Result<GltfAsset> loadGltf(const std::string& path, const GltfLimits& limits = {});

// The bytes of a .gltf or .glb; `source` names them in errors, and relative
// URIs resolve inside `folder`. An empty folder refuses every file URI
// (data: URIs and a GLB's BIN chunk still work): what the fuzzer uses.
Result<GltfAsset> decodeGltf(std::span<const std::uint8_t> bytes, GltfFormat format, const std::string& source,
                             const std::string& folder, const GltfLimits& limits = {});

} // namespace dimple
