#pragma once

#include "core/result.h"
#include "render/offscreen_target.h"

#include <span>
#include <string>
#include <string_view>

namespace dimple::app {

enum class PictureFormat { Png, Jpeg };

// 90: in a render the loss averages under a level or two, and ringing at
// hard edges (the checker's) moves under 1% of samples by more than 8
// levels; 95 costs a third more bytes to halve that, 100 two and a half times.
inline constexpr int kDefaultJpegQuality = 90;

struct PictureEncoding {
    PictureFormat format = PictureFormat::Png;
    int jpegQuality = kDefaultJpegQuality; // 1..100, JPEG only
};

// "dimple-YYYYMMDD-HHMMSS.png" (or the extension given) in the current
// directory, numbered if taken.
std::string screenshotFileName(std::string_view extension = ".png");

// The target's pixels as an 8-bit RGB PNG or a JPEG, written atomically.
Status saveScreenshot(const std::string& path, const render::RenderTarget& target, const PictureEncoding& encoding);
// The bytes saveScreenshot writes; `name` (the path, or "standard output")
// is what an error names.
Result<std::vector<std::uint8_t>> encodeScreenshot(const std::string& name, const render::RenderTarget& target,
                                                   const PictureEncoding& encoding);
// The same from pixels already read: RGBA8, top row first, width x height.
Result<std::vector<std::uint8_t>> encodePicture(const std::string& name, std::span<const std::uint8_t> rgba, int width,
                                                int height, const PictureEncoding& encoding);

} // namespace dimple::app
