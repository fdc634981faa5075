#include "support/sphere_map.h"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace dimple::test {

SphereTexel sphereTexel(int x, int y, int width, int height) {
    const float u = (float(x) + 0.5f) / float(width), v = (float(y) + 0.5f) / float(height);
    const float lat = glm::pi<float>() * (v - 0.5f), lon = glm::two_pi<float>() * u;
    const glm::vec3 n{-std::cos(lat) * std::sin(lon), std::sin(lat), -std::cos(lat) * std::cos(lon)};
    const glm::vec3 east{-std::cos(lon), 0.0f, std::sin(lon)};
    return {n, east, glm::cross(n, east)};
}

glm::vec3 objectNormal(const NormalMapImage& map, int x, int y) {
    const SphereTexel t = sphereTexel(x, y, map.width, map.height);
    const glm::vec4 m = map.texels[std::size_t(y) * map.width + x];
    return glm::normalize(m.x * t.east + m.y * t.north + m.z * t.position);
}

NormalMapImage paintedMap(int width, int height) {
    NormalMapImage map = flatNormalMap(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            // Whole turns in u, so the paint itself has no seam.
            const float a = glm::two_pi<float>() * float(x) / float(width), v = float(y) / float(height);
            const glm::vec3 n{0.25f * std::sin(6.0f * a + 7.0f * v), 0.25f * std::cos(23.0f * v - 3.0f * a), 1.0f};
            map.texels[std::size_t(y) * width + x] =
                glm::vec4(glm::normalize(n), 0.01f * std::sin(2.0f * a + 9.0f * v));
        }
    }
    return map;
}

} // namespace dimple::test
