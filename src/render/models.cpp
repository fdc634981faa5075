#include "render/models.h"

#include "gl/fenced_time.h"
#include "gl/image_texture.h"
#include "render/shapes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dimple::render {

namespace {

GLenum glFilter(GltfFilter filter) {
    switch (filter) {
    case GltfFilter::Nearest: return GL_NEAREST;
    case GltfFilter::Linear: return GL_LINEAR;
    case GltfFilter::NearestMipmapNearest: return GL_NEAREST_MIPMAP_NEAREST;
    case GltfFilter::LinearMipmapNearest: return GL_LINEAR_MIPMAP_NEAREST;
    case GltfFilter::NearestMipmapLinear: return GL_NEAREST_MIPMAP_LINEAR;
    case GltfFilter::LinearMipmapLinear: return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLenum glWrap(GltfWrap wrap) {
    switch (wrap) {
    case GltfWrap::Repeat: return GL_REPEAT;
    case GltfWrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case GltfWrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

// The material's references in TEXTURE_* order.
std::array<const GltfTextureRef*, MATERIAL_TEXTURES> textureRefs(const GltfMaterial& m) {
    std::array<const GltfTextureRef*, MATERIAL_TEXTURES> refs{};
    refs[TEXTURE_BASE_COLOR] = &m.baseColorTexture;
    refs[TEXTURE_METALLIC_ROUGHNESS] = &m.metallicRoughnessTexture;
    refs[TEXTURE_NORMAL] = &m.normalTexture;
    refs[TEXTURE_OCCLUSION] = &m.occlusionTexture;
    refs[TEXTURE_EMISSIVE] = &m.emissiveTexture;
    return refs;
}

// A texture that names no image samples as white: the same as none.
bool hasImage(const GltfAsset& asset, const GltfTextureRef& ref) {
    return ref.texture >= 0 && asset.textures[std::size_t(ref.texture)].image >= 0;
}

Mesh meshOf(const GltfPrimitive& p) {
    Mesh mesh;
    mesh.vertices.resize(p.positions.size());
    for (std::size_t i = 0; i < p.positions.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        v.position = p.positions[i];
        v.normal = p.normals[i];
        v.tangent = p.tangents.empty() ? glm::vec4(0.0f) : p.tangents[i];
        v.uv = p.texcoords0.empty() ? glm::vec2(0.0f) : p.texcoords0[i];
    }
    mesh.indices = p.indices;
    return mesh;
}

std::vector<ModelVertex> extraOf(const GltfPrimitive& p) {
    std::vector<ModelVertex> extra(p.positions.size(), ModelVertex{glm::vec2(0.0f), glm::vec4(1.0f)});
    for (std::size_t i = 0; i < p.texcoords1.size(); ++i) extra[i].uv1 = p.texcoords1[i];
    for (std::size_t i = 0; i < p.colors.size(); ++i) extra[i].color = p.colors[i];
    return extra;
}

// The sphere around the box's corners as placed: boxes of nodes turned by
// any rotation stay bounded.
Sphere placedBounds(const glm::mat4& model, glm::vec3 lo, glm::vec3 hi) {
    glm::vec3 min(std::numeric_limits<float>::max()), max(std::numeric_limits<float>::lowest());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 c{corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z};
        const glm::vec3 p = glm::vec3(model * glm::vec4(c, 1.0f));
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    return {0.5f * (min + max), 0.5f * glm::length(max - min)};
}

} // namespace

MaterialBlock materialBlock(const GltfAsset& asset, const GltfMaterial& m) {
    MaterialBlock b{};
    b.baseColor = m.baseColorFactor;
    b.params = glm::uvec4(m.unlit ? MATERIAL_UNLIT : MATERIAL_PBR, 0,
                          m.alphaMode == GltfAlphaMode::Mask    ? ALPHA_MASK
                          : m.alphaMode == GltfAlphaMode::Blend ? ALPHA_BLEND
                                                                : ALPHA_OPAQUE,
                          0);
    b.surface = glm::vec4(m.metallicFactor, m.roughnessFactor, m.alphaCutoff, m.normalScale);
    b.emissive = glm::vec4(m.emissiveFactor, m.occlusionStrength);
    const auto refs = textureRefs(m);
    for (std::size_t t = 0; t < refs.size(); ++t) {
        const GltfTextureRef& ref = *refs[t];
        if (hasImage(asset, ref)) b.params.y |= 1u << t;
        // uv' = T(offset) * R(rotation) * S(scale) * uv. R turns counter-clockwise
        // in UV space, whose v points down: u' = cu + sv, v' = -su + cv, as
        // three.js, Babylon.js and Khronos's TextureTransformTest model have
        // it (the extension's sample GLSL turns the other way:
        // KhronosGroup/glTF#1563).
        const float c = std::cos(ref.rotation), s = std::sin(ref.rotation);
        b.uvTransform[2 * t] = glm::vec4(c * ref.scale.x, s * ref.scale.y, ref.offset.x, float(ref.texCoord));
        b.uvTransform[2 * t + 1] = glm::vec4(-s * ref.scale.x, c * ref.scale.y, ref.offset.y, 0.0f);
    }
    return b;
}

bool SceneModels::sync(const std::vector<SceneModel>& models) {
    const bool same = std::equal(models.begin(), models.end(), models_.begin(), models_.end(),
                                 [](const SceneModel& a, const Uploaded& b) { return a.asset == b.asset; });
    if (same) return false;
    models_.clear();
    meshes_.clear();
    levels_.clear();
    bindings_.clear();
    uploadMs_ += gl::fencedMs([&] {
        for (const SceneModel& model : models) upload(model);
    });
    return true;
}

void SceneModels::upload(const SceneModel& model) {
    Uploaded& u = models_.emplace_back();
    u.asset = model.asset;
    if (!model.asset) return;
    const GltfAsset& asset = *model.asset;
    const std::size_t index = models_.size() - 1;
    for (std::size_t t = 0; t < asset.textures.size(); ++t) {
        const GltfTexture& texture = asset.textures[t];
        if (texture.image < 0) {
            u.textures.emplace_back();
            continue;
        }
        const GltfImage& image = asset.images[std::size_t(texture.image)];
        const gl::Sampling sampling{glFilter(texture.sampler.minFilter), glFilter(texture.sampler.magFilter),
                                    glWrap(texture.sampler.wrapS), glWrap(texture.sampler.wrapT)};
        u.textures.push_back(gl::imageTexture(fmt::format("model {} texture {}", index, t), image.width, image.height,
                                              image.rgba.data(), image.srgb, sampling));
    }
    std::vector<GltfMaterial> materials = asset.materials;
    materials.emplace_back(); // glTF's default, for primitives that name none
    for (const GltfMaterial& m : materials) u.materials.push_back(materialBlock(asset, m));
    for (std::size_t m = 0; m < asset.meshes.size(); ++m) {
        u.firstPrimitive.push_back(std::uint32_t(meshes_.size()));
        const std::vector<GltfPrimitive>& primitives = asset.meshes[m].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const GltfPrimitive& primitive = primitives[p];
            const std::vector<ModelVertex> extra = extraOf(primitive);
            meshes_.emplace_back(meshOf(primitive), extra, fmt::format("model {} mesh {} primitive {}", index, m, p));
            levels_.push_back({{IndexRange{0, std::uint32_t(primitive.indices.size())}}, {}});
            const GltfMaterial& material =
                primitive.material >= 0 ? materials[std::size_t(primitive.material)] : materials.back();
            ModelMeshBindings bindings;
            const auto refs = textureRefs(material);
            for (std::size_t t = 0; t < refs.size(); ++t)
                if (hasImage(asset, *refs[t])) bindings.textures[t] = u.textures[std::size_t(refs[t]->texture)].id();
            bindings_.push_back(bindings);
        }
    }
}

void SceneModels::addInstances(FrameObjects& frame, const Scene& scene, double timeS, std::uint32_t firstMesh) const {
    // Each model's materials join the frame's once, for all its objects.
    std::vector<std::uint32_t> firstMaterial(models_.size(), ~0u);
    for (const Object& o : scene.objects) {
        if (o.shape != Shape::Model || o.model >= models_.size() || !models_[o.model].asset) continue;
        const Uploaded& u = models_[o.model];
        const GltfAsset& asset = *u.asset;
        if (firstMaterial[o.model] == ~0u) {
            firstMaterial[o.model] = std::uint32_t(frame.materials.size());
            frame.materials.insert(frame.materials.end(), u.materials.begin(), u.materials.end());
        }
        const glm::mat4 placement = objectPlacement(o, timeS);
        for (const GltfInstance& node : asset.instances) {
            if (node.mesh < 0) continue;
            InstanceBlock instance{};
            instance.model = placement * node.world;
            const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(instance.model)));
            const bool mirrored = glm::determinant(glm::mat3(instance.model)) < 0.0f;
            instance.normal = glm::mat3x4(glm::vec4(normal[0], mirrored ? -1.0f : 1.0f), glm::vec4(normal[1], 0.0f),
                                          glm::vec4(normal[2], 0.0f));
            const std::vector<GltfPrimitive>& primitives = asset.meshes[std::size_t(node.mesh)].primitives;
            for (std::size_t p = 0; p < primitives.size(); ++p) {
                const GltfPrimitive& primitive = primitives[p];
                const std::uint32_t material =
                    primitive.material >= 0 ? std::uint32_t(primitive.material) : std::uint32_t(u.materials.size() - 1);
                const GltfMaterial* file = primitive.material >= 0 ? &asset.materials[material] : nullptr;
                instance.params = glm::uvec4(firstMaterial[o.model] + material, 0, 0, 0);
                const std::uint32_t mesh = firstMesh + u.firstPrimitive[std::size_t(node.mesh)] + std::uint32_t(p);
                const Sphere bounds = placedBounds(instance.model, primitive.boundsMin, primitive.boundsMax);
                frame.instances.push_back(instance);
                frame.draws.push_back({mesh, file && file->doubleSided, bounds, mirrored,
                                       file && file->alphaMode == GltfAlphaMode::Blend});
                frame.tracked.push_back({bounds, instanceLook(mesh, u.materials[material], instance.model)});
            }
        }
    }
}

} // namespace dimple::render
