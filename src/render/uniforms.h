#pragma once
// C++ twins of the std140 blocks in shaders/common.glsl and mirror.glsl.
// Only vec4 and mat4 members, so std140 adds no padding of its own.

#include <glm/glm.hpp>

namespace dimple::render {

struct ViewBlock {
    glm::mat4 viewProj;
    glm::mat4 invViewProj;
    glm::mat4 view;
    glm::vec4 eye;
    bool operator==(const ViewBlock&) const = default;
};

struct SceneBlock {
    glm::vec4 skyTop;
    glm::vec4 skyBottom;
    glm::vec4 toLight;
    glm::vec4 lightColor; // w ambient
};

struct MirrorBlock {
    glm::mat4 model;
    glm::vec4 centerRadius;
    glm::vec4 params; // reflectance, tint, reflection mode, view mode
    bool operator==(const MirrorBlock&) const = default;
};

static_assert(sizeof(ViewBlock) == 3 * 64 + 16);
static_assert(sizeof(SceneBlock) == 4 * 16);
static_assert(sizeof(MirrorBlock) == 64 + 2 * 16);

} // namespace dimple::render
