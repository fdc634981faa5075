#include "support/map_compare.h"

#include <algorithm>
#include <cstring>

namespace dimple::test {

int changedTexels(const NormalMapImage& a, const NormalMapImage& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.texels.size(); ++i)
        n += std::memcmp(&a.texels[i], &b.texels[i], sizeof(glm::vec4)) != 0;
    return n;
}

float largestTexelDifference(const NormalMapImage& a, const NormalMapImage& b) {
    float d = 0.0f;
    for (std::size_t i = 0; i < a.texels.size(); ++i) {
        const glm::vec4 e = glm::abs(a.texels[i] - b.texels[i]);
        d = std::max({d, e.x, e.y, e.z, e.w});
    }
    return d;
}

} // namespace dimple::test
