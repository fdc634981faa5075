#pragma once
// C++ twins of the std140 blocks in shaders/common.glsl, mirror.glsl and
// lights.glsl, and of the std430 storage blocks' entries in
// shaders/object_storage.glsl. Only 4-component vectors and matrices of
// them, so neither layout adds padding of its own.

#include "bindings.h"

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
    glm::vec4 ambient; // x: the ambient term; the lights are in LightList
};

// One instance of a mesh: its placement and its material.
struct InstanceBlock {
    glm::mat4 model;    // object -> world
    glm::mat3x4 normal; // object -> world for normals (the inverse transpose of model's 3x3); [0].w: det(model)'s sign
    glm::uvec4 params;  // x: index into the material list
};

// How an instance shades. `model` picks the shading (MATERIAL_*): the
// scene file's Lambert and unlit, and the glTF metallic-roughness BRDF.
// The fields after params are glTF's; the scene file's shapes leave them 0.
struct MaterialBlock {
    glm::vec4 baseColor; // linear rgb, a: alpha (glTF; 1 for the scene file's shapes)
    glm::vec4 checker;   // linear rgb of the odd cells, w their size in metres (0: no checker)
    glm::uvec4 params;   // x: model, y: textures present (bit TEXTURE_*), z: ALPHA_* mode
    glm::vec4 surface;   // metallic, roughness, alpha cutoff, normal scale
    glm::vec4 emissive;  // linear rgb, w: occlusion strength
    // Per texture (TEXTURE_*), KHR_texture_transform as two rows of a 2x3
    // matrix on (u, v, 1); the first row's w is the TEXCOORD set.
    glm::vec4 uvTransform[2 * MATERIAL_TEXTURES];
};

// One light of any kind; lights.glsl's lightSample() reads it.
struct LightBlock {
    glm::vec4 toLight;  // directional and spot: xyz unit vector against the light's travel
    glm::vec4 color;    // linear rgb, times the intensity
    glm::vec4 position; // point and spot: xyz; w the range, 0 for no range window
    // Spot: x, y scale and offset the cosine between the axis and the way to
    // the light, so that it runs from 0 at the outer cone to 1 at the inner.
    glm::vec4 cone;
    glm::uvec4 params; // x: kind (LIGHT_*)
};

// The light list's header, before its entries.
struct LightListHeader {
    glm::uvec4 count; // x: entries
};

struct MirrorBlock {
    glm::mat4 model;
    glm::vec4 centerRadius;
    glm::vec4 params; // reflectance, tint, reflection mode, view mode
    glm::vec4 search; // x: pixels a side of the corrected search's blocks (MirrorPass), 1: every pixel
    bool operator==(const MirrorBlock&) const = default;
};

static_assert(sizeof(ViewBlock) == 3 * 64 + 16);
static_assert(sizeof(SceneBlock) == 3 * 16);
static_assert(sizeof(InstanceBlock) == 64 + 48 + 16);
static_assert(sizeof(MaterialBlock) == 5 * 16 + 2 * MATERIAL_TEXTURES * 16);
static_assert(sizeof(LightBlock) == 5 * 16);
static_assert(sizeof(MirrorBlock) == 64 + 3 * 16);

} // namespace dimple::render
