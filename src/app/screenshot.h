#pragma once

#include "core/result.h"
#include "render/offscreen_target.h"

#include <string>

namespace dimple::app {

// "dimple-YYYYMMDD-HHMMSS.png" in the current directory, numbered if taken.
std::string screenshotFileName();

// The target's pixels as an 8-bit RGB PNG, written atomically.
Status saveScreenshot(const std::string& path, const render::RenderTarget& target);
// The bytes saveScreenshot writes to `path`, for writing with other files.
Result<std::vector<std::uint8_t>> encodeScreenshot(const std::string& path, const render::RenderTarget& target);

} // namespace dimple::app
