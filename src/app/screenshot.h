#pragma once

#include "core/result.h"
#include "render/offscreen_target.h"

#include <string>

namespace dimple::app {

enum class PictureFormat { Png, Jpeg };

// 90: a render's flat colours and gradients show no blocks or ringing a
// person would notice, at a fifth or less of the PNG's size; above 95 the
// file grows fast for what the eye cannot tell apart.
inline constexpr int kDefaultJpegQuality = 90;

struct PictureEncoding {
    PictureFormat format = PictureFormat::Png;
    int jpegQuality = kDefaultJpegQuality; // 1..100, JPEG only
};

// "dimple-YYYYMMDD-HHMMSS.png" in the current directory, numbered if taken.
std::string screenshotFileName();

// The target's pixels as an 8-bit RGB PNG or a JPEG, written atomically.
Status saveScreenshot(const std::string& path, const render::RenderTarget& target, const PictureEncoding& encoding);
// The bytes saveScreenshot writes; `name` (the path, or "standard output")
// is what an error names.
Result<std::vector<std::uint8_t>> encodeScreenshot(const std::string& name, const render::RenderTarget& target,
                                                   const PictureEncoding& encoding);

} // namespace dimple::app
