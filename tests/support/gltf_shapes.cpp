#include "support/gltf_shapes.h"

#include <array>
#include <cstdint>
#include <utility>

namespace dimple::test {

int addBoxMesh(GltfBuilder& b, glm::vec3 size, bool facingIn) {
    // Corner i has x from bit 0, y from bit 1, z from bit 2.
    std::vector<float> corners;
    for (int i = 0; i < 8; ++i)
        for (int axis = 0; axis < 3; ++axis) corners.push_back((i >> axis & 1 ? 0.5f : -0.5f) * size[axis]);
    // Each face's corners in order around it.
    constexpr std::array<std::array<std::uint16_t, 4>, 6> faces{
        {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}}};
    const auto corner = [&corners](std::uint16_t i) {
        return glm::vec3(corners[3u * i], corners[3u * i + 1], corners[3u * i + 2]);
    };
    std::vector<std::uint16_t> indices;
    for (const auto& q : faces)
        for (std::array<std::uint16_t, 3> t : {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]}}) {
            // Turned so that its normal points away from the centre, or towards it.
            const glm::vec3 a = corner(t[0]), n = glm::cross(corner(t[1]) - a, corner(t[2]) - a);
            if ((glm::dot(n, a) < 0.0f) != facingIn) std::swap(t[1], t[2]);
            indices.insert(indices.end(), t.begin(), t.end());
        }
    const int positions = b.addPositions(corners);
    b.json["accessors"][positions]["min"] = {-0.5f * size.x, -0.5f * size.y, -0.5f * size.z};
    b.json["accessors"][positions]["max"] = {0.5f * size.x, 0.5f * size.y, 0.5f * size.z};
    return b.addMesh({{"POSITION", positions}}, b.addAccessor(indices, "SCALAR", kGlUnsignedShort));
}

int addCamera(GltfBuilder& b, float yfovRad, glm::vec3 translation, glm::vec4 rotation) {
    b.json["cameras"].push_back({{"type", "perspective"}, {"perspective", {{"yfov", yfovRad}, {"znear", 0.05}}}});
    const int camera = int(b.json["cameras"].size()) - 1;
    b.addRootNode({{"camera", camera},
                   {"translation", {translation.x, translation.y, translation.z}},
                   {"rotation", {rotation.x, rotation.y, rotation.z, rotation.w}}});
    return camera;
}

} // namespace dimple::test
