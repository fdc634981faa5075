#pragma once
// Choosing the environment cube's face size from how large the mirror is on
// screen: a mirror far away must not pay for a 1024-texel cube.

#include <glm/glm.hpp>

namespace dimple {

inline constexpr int kMinAutoCubeSize = 128;
inline constexpr int kMaxAutoCubeSize = 1024;

// Radius in pixels of a sphere seen by a perspective camera (the camera
// inside it: the whole view).
float projectedRadiusPx(glm::vec3 eye, glm::vec3 center, float radius, float fovYRad, int viewportHeight);

// Near a mirror's middle, one screen pixel spans 2/r radians of reflected
// direction (the reflection doubles the normal's turn) and one texel near a
// face's centre spans (pi/2)/N. Two texels per pixel keeps the corrected
// lookup's magnification of near objects sharp. Sizes are powers of two;
// the size changes only once the need is 25% past a step, so a mirror
// hovering at a boundary does not reallocate every frame.
int autoCubeSize(float mirrorRadiusPx, int current);

} // namespace dimple
