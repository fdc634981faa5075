#pragma once
// An exact CPU ray tracer of dimple scenes: the reference a GPU frame is
// compared against. It follows the renderer's conventions (camera, sRGB,
// lighting, sky, mirror ball) and nothing else, with analytic intersections
// in double precision, one primary ray through each pixel centre and one
// mirror bounce. The ball's normal map and tint are not modelled: the
// reference ball is a perfect sphere, i.e. the "corrected" reflection. A
// mesh mirror (MirrorDesc::mesh) is its triangles with interpolated normals.
// Reflected rays never meet the mirror: a concave one would see itself, which
// the renderer's cube cannot show either.

#include "scene/scene.h"
#include "support/image_compare.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace dimple::test {

struct ReferenceFrame {
    RgbImage image;
    std::vector<std::uint8_t> ballMask; // 1 where the primary ray's first hit is the ball
    // Per pixel: index into scene.objects of what is seen (directly, or in the
    // ball where ballMask is set); -1 for the sky.
    std::vector<std::int32_t> objectId;
};

// Traces width x height pixels of the scene at time timeS (orbits move).
// With includeBall false the ball is left out entirely.
ReferenceFrame traceReference(const Scene& scene, int width, int height, double timeS, bool includeBall = true);

// The exact piecewise sRGB transfer curve, per channel.
glm::vec3 srgbToLinear(glm::vec3 c);
glm::vec3 linearToSrgb(glm::vec3 c);

} // namespace dimple::test
