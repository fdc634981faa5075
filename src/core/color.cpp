#include "core/color.h"

#include <cmath>

namespace dimple {

namespace {
float toLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float toSrgb(float c) { return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }
} // namespace

glm::vec3 srgbToLinear(glm::vec3 c) { return {toLinear(c.r), toLinear(c.g), toLinear(c.b)}; }
glm::vec3 linearToSrgb(glm::vec3 c) { return {toSrgb(c.r), toSrgb(c.g), toSrgb(c.b)}; }

} // namespace dimple
