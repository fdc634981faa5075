#pragma once
// JPEG files, through libjpeg-turbo: rendered pictures only. A normal map is
// never written as JPEG: its loss would bend the normals a person dented.
// Bad input of any kind is an Error, never a crash or a print.

#include "core/result.h"
#include "scene/png_image.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace dimple {

// libjpeg's own scale: 1 is the smallest file, 100 the least loss.
inline constexpr int kMinJpegQuality = 1, kMaxJpegQuality = 100;

// An 8-bit RGB picture (samples scaled by 257, as readPng gives them), at
// 1 <= quality <= 100. Colour is kept at full
// resolution (4:4:4): a render's coloured edges are a pixel wide, and
// halving the colour resolution, as most encoders do by default, smears them.
// Fails as "NAME: cannot save: <reason>".
Result<std::vector<std::uint8_t>> encodeJpeg(const std::string& name, const Image16& image, int quality);

// A JPEG as 8-bit RGB (sourceBitDepth 8, samples scaled by 257), at
// most maxPixels: what the tests read encodeJpeg's files back with. Errors
// read "NAME: what is wrong".
Result<Image16> decodeJpeg(std::span<const std::uint8_t> bytes, const std::string& name,
                           std::uint64_t maxPixels = 64ull << 20);

} // namespace dimple
