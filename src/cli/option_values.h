#pragma once
// The values options take, from text: numbers, sizes, points. Each error
// names what was written, and the whole value when a number was one part of it.

#include "core/result.h"

#include <glm/glm.hpp>

#include <string>
#include <string_view>

namespace dimple::cli {

// Larger than any GL implementation's framebuffer; the GL's own limit is
// checked again once a context exists.
inline constexpr int kMaxDimension = 16384;

// `whole` is the option's value that `s` is part of (or is).
template <typename T> Result<T> parseFloat(std::string_view s, const std::string& whole); // float, double: finite
Result<int> parseInt(std::string_view s, const std::string& whole);

// "WxH", 1 to kMaxDimension a side; "X,Y,Z".
Result<glm::ivec2> parseSize(const std::string& text);
Result<glm::vec3> parseVec3(const std::string& text);

} // namespace dimple::cli
