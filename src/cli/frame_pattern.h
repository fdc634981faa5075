#pragma once
// A picture sequence's name: frame-%04d.png numbers its frames printf's
// way, from 0 (the frame at --time). Only the one integer is a conversion;
// %% is a percent sign.

#include "core/result.h"

#include <optional>
#include <string>

namespace dimple::cli {

struct FramePattern {
    std::string prefix, suffix;
    int width = 0; // digits at least, as %04d's 4
    bool zeroPadded = false;

    std::string name(int frame) const;
};

// The pattern, or nothing when the name has no conversion (it names one
// file as written). An error for anything printf would read otherwise: a
// second conversion, %s, a % at the end.
Result<std::optional<FramePattern>> parseFramePattern(const std::string& path);

} // namespace dimple::cli
