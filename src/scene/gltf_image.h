#pragma once
// The images a glTF file holds (PNG or JPEG, from a file, a data: URI or a
// bufferView), decoded to 8-bit RGBA. PNG goes through png_image; JPEG
// through stb_image, whose types stay in gltf_image.cpp.

#include "core/result.h"
#include "scene/gltf_asset.h"

#include <cstdint>
#include <span>

namespace dimple {

// Checked against the size a file declares, before anything is allocated for it.
struct GltfImageLimits {
    int maxDimension = 16384;
    std::uint64_t maxPixels = 64ull << 20;
};

// Errors say what is wrong, without a place: the caller knows which image
// it was. GltfImage::srgb is left false; the material's use sets it.
Result<GltfImage> decodeGltfImage(std::span<const std::uint8_t> bytes, const GltfImageLimits& limits);

} // namespace dimple
