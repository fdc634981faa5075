#pragma once
// The exact piecewise sRGB transfer curve (IEC 61966-2-1). Scene colours are
// sRGB; shading happens in linear light.

#include <glm/glm.hpp>

namespace dimple {

glm::vec3 srgbToLinear(glm::vec3 c);
glm::vec3 linearToSrgb(glm::vec3 c);

} // namespace dimple
