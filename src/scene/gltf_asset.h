#pragma once
// A glTF 2.0 file as dimple holds it once loaded: the file's meshes,
// materials and images, and its default scene flattened into placements.
// No tinygltf type appears here; gltf_file.cpp converts to these and is the
// only place that knows the parser. Like Filament's gltfio, the resources
// (meshes, images) are kept apart from their placements (instances): a mesh
// that many nodes use is here once.
//
// Conventions are glTF's: right-handed, +Y up, metres, matrices column-major
// (glm's), UV origin at the image's top-left, colour factors linear.

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace dimple {

// One triangle list. Every vertex array is empty or positions.size() long.
struct GltfPrimitive {
    std::vector<glm::vec3> positions;
    // Always filled: where the file gives none, flat normals are computed
    // (glTF requires it), the vertices unshared so each triangle has its own.
    std::vector<glm::vec3> normals;
    std::vector<glm::vec4> tangents; // xyz, w = handedness; empty when the file has none or gave no normals
    std::vector<glm::vec2> texcoords0, texcoords1;
    std::vector<glm::vec4> colors;              // COLOR_0, linear RGBA (RGB files get alpha 1)
    std::vector<std::uint32_t> indices;         // counter-clockwise triangles, each index < positions.size()
    int material = -1;                          // index into GltfAsset::materials; -1: glTF's default material
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; // of the positions, in the mesh's own frame
};

struct GltfMesh {
    std::string name;
    std::vector<GltfPrimitive> primitives;
};

// A material's use of a texture: which texture, which TEXCOORD set, and
// KHR_texture_transform (uv' = T(offset) * R(rotation) * S(scale) * uv).
struct GltfTextureRef {
    int texture = -1; // index into GltfAsset::textures; -1: none
    int texCoord = 0; // 0 or 1; KHR_texture_transform's texCoord, when given, has replaced the material's
    glm::vec2 offset{0.0f};
    float rotation = 0.0f; // radians, counter-clockwise in UV space
    glm::vec2 scale{1.0f};
};

enum class GltfAlphaMode { Opaque, Mask, Blend };

struct GltfMaterial {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    GltfTextureRef baseColorTexture;
    float metallicFactor = 1.0f, roughnessFactor = 1.0f;
    GltfTextureRef metallicRoughnessTexture; // roughness in G, metalness in B
    GltfTextureRef normalTexture;
    float normalScale = 1.0f;
    GltfTextureRef occlusionTexture; // in R
    float occlusionStrength = 1.0f;
    glm::vec3 emissiveFactor{0.0f};
    GltfTextureRef emissiveTexture;
    GltfAlphaMode alphaMode = GltfAlphaMode::Opaque;
    float alphaCutoff = 0.5f; // Mask only
    bool doubleSided = false;
    bool unlit = false; // KHR_materials_unlit
};

enum class GltfWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class GltfFilter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear
};

// Where the file leaves a filter out the spec lets the viewer choose:
// trilinear minification and linear magnification, the usual choice.
struct GltfSampler {
    GltfFilter magFilter = GltfFilter::Linear;
    GltfFilter minFilter = GltfFilter::LinearMipmapLinear;
    GltfWrap wrapS = GltfWrap::Repeat, wrapT = GltfWrap::Repeat;
};

struct GltfTexture {
    int image = -1; // index into GltfAsset::images; -1: the file names none (sample as white)
    GltfSampler sampler;
};

// Decoded to 8-bit RGBA whatever the file held; rows top to bottom, so
// texel (0, 0) is at uv (0, 0).
struct GltfImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    // glTF stores colour (base colour, emissive) in sRGB and data (normals,
    // metal/roughness, occlusion) linearly; an image's use decides.
    bool srgb = false;
};

// One node that draws a mesh, with its place in the world.
struct GltfInstance {
    int mesh = -1;
    int node = -1;
    glm::mat4 world{1.0f};
    // det(world) < 0: a mirroring transform, which turns counter-clockwise
    // triangles clockwise; front faces must be flipped to match.
    bool mirrored = false;
};

// A perspective camera, placed by its node. It looks down its local -Z with +Y up.
struct GltfCamera {
    int camera = -1, node = -1;
    glm::mat4 world{1.0f};
    float yfovRad = 0.8f;
    float aspectRatio = 0.0f; // 0: the viewport's
    float znear = 0.1f;
    float zfar = 0.0f; // 0: infinite
};

enum class GltfLightType { Directional, Point, Spot };

// KHR_lights_punctual, placed by its node: lights shine down their local -Z.
struct GltfLight {
    int light = -1, node = -1;
    GltfLightType type = GltfLightType::Point;
    glm::vec3 color{1.0f};                                    // linear
    float intensity = 1.0f;                                   // lux for directional, candela otherwise
    float range = 0.0f;                                       // 0: infinite
    float innerConeAngle = 0.0f, outerConeAngle = 0.7853982f; // radians, spot only
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // unit, the way the light travels
};

struct GltfAsset {
    std::vector<GltfMesh> meshes;
    std::vector<GltfMaterial> materials;
    std::vector<GltfTexture> textures;
    std::vector<GltfImage> images;
    // The default scene's (else the first scene's) nodes, depth first in file order.
    int scene = -1; // -1: the file has no scenes; every root node is placed
    std::vector<GltfInstance> instances;
    std::vector<std::string> nodeNames; // every node's, by index; "" where the file names none
    std::vector<GltfCamera> cameras;    // perspective only; cameras.front() is the first
    std::vector<GltfLight> lights;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; // of every instance, in the world; zero when none
    // What was read but not used (skins, animations, morph targets,
    // orthographic cameras, points and lines), one line each.
    std::vector<std::string> warnings;
};

} // namespace dimple
