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
// face's centre spans (pi/2)/N, so N = (pi/4) r is a texel a pixel; two a
// pixel keep edges sharp through bilinear filtering. The corrected lookup
// then magnifies what is near: an object one mirror radius from the surface
// is twice as near to it as to the centre the cube is captured from, so it
// takes twice that again, four a pixel. (At two, the accuracy scenes' near
// objects fell to 0.957 of their pixels right, under the 0.97 that
// reflection_accuracy_gltest asks.)
inline constexpr float kAutoCubeTexelsPerPixel = 4.0f;

// The face size for a mirror of that radius on screen: a power of two, and
// it changes only once the need is 25% past a step, so a mirror hovering at
// a boundary does not reallocate every frame.
int autoCubeSize(float mirrorRadiusPx, int current);

} // namespace dimple
