#include "cli/frame_pattern.h"

#include <fmt/format.h>

#include <cctype>

namespace dimple::cli {

namespace {

// A width past this is a typo, and would make names longer than a file system takes.
constexpr int kMaxWidth = 32;

} // namespace

std::string FramePattern::name(int frame) const {
    const std::string number = zeroPadded ? fmt::format("{:0{}d}", frame, width) : fmt::format("{:{}d}", frame, width);
    return prefix + number + suffix;
}

Result<std::optional<FramePattern>> parseFramePattern(const std::string& path) {
    FramePattern pattern;
    bool found = false;
    std::string* text = &pattern.prefix;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (path[i] != '%') {
            *text += path[i];
            continue;
        }
        if (i + 1 < path.size() && path[i + 1] == '%') {
            *text += '%';
            ++i;
            continue;
        }
        const std::size_t start = i++;
        const bool zero = i < path.size() && path[i] == '0';
        int width = 0;
        for (; i < path.size() && std::isdigit(static_cast<unsigned char>(path[i])); ++i)
            width = std::min(width * 10 + (path[i] - '0'), kMaxWidth + 1);
        if (i >= path.size() || path[i] != 'd')
            return Error{
                fmt::format("{}: '{}' at {} is not a frame number: write %d or %04d, and %% for a percent sign", path,
                            path.substr(start, i + 1 - start), start + 1)};
        if (found) return Error{fmt::format("{}: one %d numbers the frames; this name has two", path)};
        if (width > kMaxWidth) return Error{fmt::format("{}: a frame number {} digits wide is too wide", path, width)};
        found = true;
        pattern.width = width;
        pattern.zeroPadded = zero;
        text = &pattern.suffix;
    }
    if (!found) return std::optional<FramePattern>{};
    return std::optional<FramePattern>{pattern};
}

} // namespace dimple::cli
