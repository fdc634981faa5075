#include "support/reference_models.h"
#include "support/reference_tracer.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace dimple::test {

namespace {

using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

// glTF's default material: white, fully metallic, fully rough.
const GltfMaterial kDefaultMaterial{};

int wrap(int i, int size, GltfWrap mode) {
    switch (mode) {
    case GltfWrap::ClampToEdge: return std::clamp(i, 0, size - 1);
    case GltfWrap::MirroredRepeat: {
        const int k = ((i % (2 * size)) + 2 * size) % (2 * size);
        return k < size ? k : 2 * size - 1 - k;
    }
    case GltfWrap::Repeat: break;
    }
    return ((i % size) + size) % size;
}

dvec4 texel(const GltfImage& image, int x, int y, bool srgb) {
    const std::uint8_t* p = &image.rgba[4 * (std::size_t(y) * std::size_t(image.width) + std::size_t(x))];
    const glm::vec3 rgb = glm::vec3(p[0], p[1], p[2]) / 255.0f;
    return dvec4(srgb ? srgbToLinear(rgb) : rgb, p[3] / 255.0);
}

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, its
// rotation matrix as the extension writes it.
dvec2 transformed(const GltfTextureRef& ref, dvec2 uv) {
    const dvec2 s = dvec2(ref.scale) * uv;
    const double c = std::cos(double(ref.rotation)), n = std::sin(double(ref.rotation));
    return dvec2(ref.offset) + dvec2(c * s.x + n * s.y, -n * s.x + c * s.y);
}

// In linear light, filtered there as the GL filters an sRGB texture.
dvec4 sampleImage(const GltfImage& image, const GltfSampler& sampler, dvec2 uv, bool srgb) {
    // glTF's UV origin is the image's top-left, and the image's rows run top to bottom.
    const double x = uv.x * image.width - 0.5, y = uv.y * image.height - 0.5;
    const auto at = [&](int i, int j) {
        return texel(image, wrap(i, image.width, sampler.wrapS), wrap(j, image.height, sampler.wrapT), srgb);
    };
    if (sampler.magFilter == GltfFilter::Nearest) return at(int(std::floor(x + 0.5)), int(std::floor(y + 0.5)));
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), fx), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

template <typename T> T interpolate(const std::vector<T>& values, const std::uint32_t (&index)[3], double u, double v) {
    using D = glm::vec<T::length(), double>;
    return T((1.0 - u - v) * D(values[index[0]]) + u * D(values[index[1]]) + v * D(values[index[2]]));
}

// White where the material names no texture, or the primitive lacks its UV set.
dvec4 sampleTexture(const GltfAsset& asset, const GltfTextureRef& ref, const GltfPrimitive& primitive,
                    const std::uint32_t (&index)[3], double u, double v, bool srgb) {
    const std::vector<glm::vec2>& uvs = ref.texCoord == 1 ? primitive.texcoords1 : primitive.texcoords0;
    if (ref.texture < 0 || std::size_t(ref.texture) >= asset.textures.size() || uvs.empty()) return dvec4(1.0);
    const GltfTexture& texture = asset.textures[std::size_t(ref.texture)];
    if (texture.image < 0 || std::size_t(texture.image) >= asset.images.size()) return dvec4(1.0);
    const GltfImage& image = asset.images[std::size_t(texture.image)];
    if (image.width <= 0 || image.height <= 0) return dvec4(1.0);
    return sampleImage(image, texture.sampler, transformed(ref, dvec2(interpolate(uvs, index, u, v))), srgb);
}

} // namespace

ReferenceModels::ReferenceModels(const Scene& scene, double timeS) : bvh_(place(scene, timeS)) {}

std::vector<BvhTriangle> ReferenceModels::place(const Scene& scene, double timeS) {
    std::vector<BvhTriangle> triangles;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        if (o.shape != Shape::Model || o.model >= scene.models.size() || !scene.models[o.model].asset) continue;
        const GltfAsset& asset = *scene.models[o.model].asset;
        const glm::dmat4 placement(objectPlacement(o, timeS));
        for (const GltfInstance& instance : asset.instances) {
            if (instance.mesh < 0 || std::size_t(instance.mesh) >= asset.meshes.size()) continue;
            const glm::dmat4 world = placement * glm::dmat4(instance.world);
            const double det = glm::determinant(glm::dmat3(world));
            if (det == 0.0) continue; // flattened to nothing: no ray can see it
            // A mirroring placement turns the file's counter-clockwise fronts clockwise: swap two corners back.
            const bool mirrored = det < 0.0;
            const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
            for (const GltfPrimitive& primitive : asset.meshes[std::size_t(instance.mesh)].primitives) {
                const bool named = primitive.material >= 0 && std::size_t(primitive.material) < asset.materials.size();
                const std::uint32_t p = std::uint32_t(placements_.size());
                placements_.push_back({&asset, &primitive,
                                       named ? &asset.materials[std::size_t(primitive.material)] : &kDefaultMaterial,
                                       normalMatrix, int(i)});
                for (std::size_t k = 0; k + 2 < primitive.indices.size(); k += 3) {
                    Corners c{p, {primitive.indices[k], primitive.indices[k + 1], primitive.indices[k + 2]}};
                    if (mirrored) std::swap(c.index[1], c.index[2]);
                    const auto corner = [&](int j) {
                        return dvec3(world * glm::dvec4(dvec3(primitive.positions[c.index[j]]), 1.0));
                    };
                    triangles.push_back({corner(0), corner(1), corner(2)});
                    corners_.push_back(c);
                }
            }
        }
    }
    return triangles;
}

dvec4 ReferenceModels::baseColorAt(const Corners& c, double u, double v) const {
    const Placement& p = placements_[c.placement];
    dvec4 color = dvec4(p.material->baseColorFactor) *
                  sampleTexture(*p.asset, p.material->baseColorTexture, *p.primitive, c.index, u, v, true);
    if (!p.primitive->colors.empty()) color *= dvec4(interpolate(p.primitive->colors, c.index, u, v));
    return color;
}

std::optional<ModelHit> ReferenceModels::nearest(dvec3 origin, dvec3 dir, double tMax) const {
    const std::optional<TriangleHit> hit = bvh_.nearest(origin, dir, tMax, [this](const TriangleHit& h) {
        const Corners& c = corners_[h.triangle];
        const GltfMaterial& m = *placements_[c.placement].material;
        if (!h.front && !m.doubleSided) return false;
        return m.alphaMode != GltfAlphaMode::Mask || baseColorAt(c, h.u, h.v).a >= double(m.alphaCutoff);
    });
    if (!hit) return std::nullopt;
    const int object = placements_[corners_[hit->triangle].placement].object;
    return ModelHit{hit->t, object, hit->triangle, hit->u, hit->v, hit->front};
}

ModelSurface ReferenceModels::surface(const ModelHit& hit) const {
    const Corners& c = corners_[hit.triangle];
    const Placement& p = placements_[c.placement];
    const GltfMaterial& m = *p.material;
    const GltfPrimitive& primitive = *p.primitive;
    const auto sample = [&](const GltfTextureRef& ref, bool srgb) {
        return sampleTexture(*p.asset, ref, primitive, c.index, hit.u, hit.v, srgb);
    };
    ModelSurface s;
    s.baseColor = dvec3(baseColorAt(c, hit.u, hit.v));
    s.unlit = m.unlit;
    // Roughness in green, metalness in blue (glTF).
    const dvec4 metalRough = sample(m.metallicRoughnessTexture, false);
    s.metallic = std::clamp(double(m.metallicFactor) * metalRough.b, 0.0, 1.0);
    s.roughness = std::clamp(double(m.roughnessFactor) * metalRough.g, 0.0, 1.0);
    s.occlusion = 1.0 + double(m.occlusionStrength) * (sample(m.occlusionTexture, false).r - 1.0);
    s.emissive = dvec3(m.emissiveFactor) * dvec3(sample(m.emissiveTexture, true));
    // The loader fills normals where the file has none (flat, as glTF requires).
    s.normal = glm::normalize(p.normalMatrix * dvec3(interpolate(primitive.normals, c.index, hit.u, hit.v)));
    if (!hit.front) s.normal = -s.normal; // glTF: a double-sided material's back faces have their normals reversed
    return s;
}

glm::dvec3 gltfBrdf(const ModelSurface& s, dvec3 n, dvec3 toViewer, dvec3 toLight) {
    const double nl = glm::dot(n, toLight);
    if (!(nl > 0.0)) return dvec3(0.0);
    // As the renderer: a shading normal turned a hair away from the viewer still shades.
    const double nv = std::max(glm::dot(n, toViewer), 1e-4);
    const dvec3 h = glm::normalize(toLight + toViewer);
    const double nh = std::max(glm::dot(n, h), 0.0), vh = std::clamp(glm::dot(toViewer, h), 0.0, 1.0);
    // Perfectly smooth GGX is a delta no light can hit: the renderer's floor on alpha.
    const double alpha = std::max(s.roughness * s.roughness, 1e-3), a2 = alpha * alpha;
    const double d = a2 / (glm::pi<double>() * std::pow(nh * nh * (a2 - 1.0) + 1.0, 2.0));
    const double visibility =
        0.5 / (nl * std::sqrt(nv * nv * (1.0 - a2) + a2) + nv * std::sqrt(nl * nl * (1.0 - a2) + a2));
    const dvec3 f0 = glm::mix(dvec3(0.04), s.baseColor, s.metallic);
    const dvec3 fresnel = f0 + (1.0 - f0) * std::pow(1.0 - vh, 5.0);
    const dvec3 diffuse = (1.0 - fresnel) * (1.0 - s.metallic) * s.baseColor / glm::pi<double>();
    return glm::pi<double>() * (diffuse + fresnel * d * visibility);
}

glm::dvec3 gltfUnlitTerms(const ModelSurface& s, double ambient) {
    return ambient * s.occlusion * (1.0 - s.metallic) * s.baseColor + s.emissive;
}

} // namespace dimple::test
