#include "core/cube_size.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace dimple {

float projectedRadiusPx(glm::vec3 eye, glm::vec3 center, float radius, float fovYRad, int viewportHeight) {
    const float d = glm::distance(eye, center);
    const float pixelsPerTan = 0.5f * float(viewportHeight) / std::tan(0.5f * fovYRad);
    if (d <= radius) return float(viewportHeight);
    return pixelsPerTan * radius / std::sqrt(d * d - radius * radius);
}

int autoCubeSize(float mirrorRadiusPx, int current) {
    constexpr float kHysteresis = 1.25f;
    const float need = kAutoCubeTexelsPerPixel * glm::quarter_pi<float>() * mirrorRadiusPx;
    auto clampSize = [](int n) { return std::clamp(n, kMinAutoCubeSize, kMaxAutoCubeSize); };
    int chosen = kMinAutoCubeSize;
    while (chosen < kMaxAutoCubeSize && float(chosen) < need) chosen *= 2;
    if (current <= 0) return chosen;
    current = clampSize(current);
    if (chosen > current && need > float(current) * kHysteresis) return chosen;
    if (chosen < current && need * kHysteresis < float(current / 2)) return chosen;
    return current;
}

} // namespace dimple
