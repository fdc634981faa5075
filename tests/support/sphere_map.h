// What a texel of the mirror's normal map stands for on the unit sphere, in
// closed form (scene/mesh.h's layout: u east from the seam at -Z, v south
// to north), so crater tests can say where on the ball each texel is and
// which way its stored normal points, without asking the code under test.
#pragma once

#include "scene/normal_map_file.h"

#include <glm/glm.hpp>

#include <cstring>

namespace dimple::test {

struct SphereTexel {
    glm::vec3 position; // on the unit sphere; also the outward normal
    glm::vec3 east;     // the tangent: +u
    glm::vec3 north;    // the bitangent: +v
};

SphereTexel sphereTexel(int x, int y, int width, int height);

// Texel (x, y)'s tangent-space normal, in object space.
glm::vec3 objectNormal(const NormalMapImage& map, int x, int y);

// Hand-painted detail: every normal tilted a little, in swirls, with a
// gentle height pattern; so a test notices a stamp that loses what was there.
NormalMapImage paintedMap(int width, int height);

inline bool sameBits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace dimple::test
