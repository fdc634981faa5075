#include "scene/mirror_mesh.h"

#include "scene/gltf_file.h"
#include "scene/tangents.h"
#include "scene/uv_overlap.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace dimple {
namespace {

// The node's instance, or the file's only one; otherwise an error naming
// what there is to choose from.
Result<const GltfInstance*> chooseInstance(const GltfAsset& asset, const std::string& path, const std::string& node) {
    const auto nameOf = [&](int index) {
        const std::string& name = asset.nodeNames.at(std::size_t(index));
        return name.empty() ? fmt::format("nodes[{}] (unnamed)", index) : "\"" + name + "\"";
    };
    std::string meshNodes;
    for (const GltfInstance& instance : asset.instances)
        meshNodes += (meshNodes.empty() ? "" : ", ") + nameOf(instance.node);
    if (meshNodes.empty()) meshNodes = "none";
    if (node.empty()) {
        if (asset.instances.size() == 1) return &asset.instances.front();
        return Error{fmt::format("{}: holds {} meshes in its scene; name one with a node (\"node\" in ball.mesh, "
                                 "or --mirror-mesh FILE:NODE), one of: {}",
                                 path, asset.instances.size(), meshNodes)};
    }
    for (const GltfInstance& instance : asset.instances)
        if (asset.nodeNames.at(std::size_t(instance.node)) == node) return &instance;
    const bool exists = std::find(asset.nodeNames.begin(), asset.nodeNames.end(), node) != asset.nodeNames.end();
    return Error{fmt::format("{}: node \"{}\" {}; the nodes with a mesh: {}", path, node,
                             exists ? "has no mesh in the file's scene" : "does not exist", meshNodes)};
}

// The triangles of one primitive, with its tangents or generated ones, and
// without the triangles of no area: no ray hits them, and they have no
// tangent to give.
Mesh primitiveMesh(const GltfPrimitive& p, bool& generated) {
    Mesh mesh;
    mesh.vertices.resize(p.positions.size());
    for (std::size_t i = 0; i < p.positions.size(); ++i) {
        const glm::vec2 uv = p.texcoords0[i];
        mesh.vertices[i] = {
            p.positions[i], p.normals[i], p.tangents.empty() ? glm::vec4(0.0f) : p.tangents[i], {uv.x, 1.0f - uv.y}};
    }
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]],
                        c = p.positions[p.indices[t + 2]];
        const glm::vec3 normal = glm::cross(b - a, c - a);
        if (glm::dot(normal, normal) > 0.0f)
            mesh.indices.insert(mesh.indices.end(), {p.indices[t], p.indices[t + 1], p.indices[t + 2]});
    }
    if (p.tangents.empty()) {
        generateTangents(mesh);
        generated = true;
    }
    return mesh;
}

// Into metres in the mirror's own frame. Normals take the inverse
// transpose; a mirroring transform turns the winding and the handedness.
void bake(Mesh& mesh, const glm::mat4& transform) {
    const glm::mat3 linear(transform);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const float handedness = glm::determinant(linear) < 0.0f ? -1.0f : 1.0f;
    for (Vertex& v : mesh.vertices) {
        v.position = glm::vec3(transform * glm::vec4(v.position, 1.0f));
        v.normal = glm::normalize(normalMatrix * v.normal);
        v.tangent = glm::vec4(glm::normalize(linear * glm::vec3(v.tangent)), v.tangent.w * handedness);
    }
    if (handedness < 0.0f)
        for (std::size_t t = 0; t < triangleCount(mesh); ++t)
            std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
}

// glTF's image rows run top to bottom and hold n * 0.5 + 0.5; the map's
// rows run bottom to top. The scale stretches x and y, as glTF defines it.
NormalMapImage normalTexture(const GltfImage& image, float scale) {
    NormalMapImage map;
    map.width = image.width;
    map.height = image.height;
    map.texels.resize(std::size_t(image.width) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* t =
                &image.rgba[(std::size_t(image.height - 1 - y) * std::size_t(image.width) + std::size_t(x)) * 4];
            glm::vec3 n = glm::vec3(t[0], t[1], t[2]) / 127.5f - 1.0f;
            n = glm::vec3(n.x * scale, n.y * scale, n.z);
            const float length = glm::length(n);
            map.texels[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] =
                glm::vec4(length > 1e-6f ? n / length : glm::vec3(0, 0, 1), 0.0f);
        }
    return map;
}

std::optional<NormalMapImage> materialNormals(const GltfAsset& asset, const GltfPrimitive& p,
                                              std::vector<std::string>& warnings) {
    if (p.material < 0) return std::nullopt;
    const GltfMaterial& material = asset.materials.at(std::size_t(p.material));
    const GltfTextureRef& ref = material.normalTexture;
    if (ref.texture < 0) return std::nullopt;
    const int image = asset.textures.at(std::size_t(ref.texture)).image;
    if (image < 0) return std::nullopt;
    if (ref.texCoord != 0) {
        warnings.push_back(
            "mirror mesh: its normalTexture reads TEXCOORD_1, which craters cannot share; a flat map is used");
        return std::nullopt;
    }
    return normalTexture(asset.images.at(std::size_t(image)), material.normalScale);
}

} // namespace

Result<MirrorMesh> loadMirrorMesh(const std::string& path, const std::string& node, glm::vec3 scale) {
    auto loaded = loadGltf(path);
    if (!loaded) return loaded.error();
    const GltfAsset& asset = *loaded;
    const auto chosen = chooseInstance(asset, path, node);
    if (!chosen) return chosen.error();
    const GltfInstance& instance = **chosen;
    const GltfMesh& gltfMesh = asset.meshes.at(std::size_t(instance.mesh));
    const std::string where = fmt::format("meshes[{}]", instance.mesh);

    std::size_t triangles = 0;
    for (std::size_t i = 0; i < gltfMesh.primitives.size(); ++i) {
        const GltfPrimitive& p = gltfMesh.primitives[i];
        if (p.texcoords0.empty())
            return Error{fmt::format("{}: {}.primitives[{}] has no TEXCOORD_0: a mirror needs UVs for its normal map",
                                     path, where, i)};
        triangles += p.indices.size() / 3;
    }
    if (triangles > kMaxMirrorTriangles)
        return Error{fmt::format("{}: {} has {} triangles, more than a mirror's {}", path, where, triangles,
                                 kMaxMirrorTriangles)};

    MirrorMesh out;
    out.warnings = asset.warnings;
    for (const GltfPrimitive& p : gltfMesh.primitives) {
        const Mesh part = primitiveMesh(p, out.tangentsGenerated);
        const auto base = std::uint32_t(out.mesh.vertices.size());
        out.mesh.vertices.insert(out.mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
        for (std::uint32_t index : part.indices) out.mesh.indices.push_back(base + index);
    }
    if (out.mesh.indices.empty())
        return Error{fmt::format("{}: {}: every one of its {} triangles has zero area", path, where, triangles)};
    bake(out.mesh, glm::scale(glm::mat4(1.0f), scale) * instance.world);

    out.boundsMin = glm::vec3(INFINITY);
    out.boundsMax = glm::vec3(-INFINITY);
    for (const Vertex& v : out.mesh.vertices) {
        out.boundsMin = glm::min(out.boundsMin, v.position);
        out.boundsMax = glm::max(out.boundsMax, v.position);
    }
    out.uvOverlap = uvOverlapFraction(out.mesh);
    // Below half a percent is rasterising noise along chart borders, not a layout that repeats.
    if (out.uvOverlap >= 0.005f)
        out.warnings.push_back(fmt::format("mirror mesh: {:.0f}% of its UV area overlaps; dents there repeat",
                                           std::round(100.0f * out.uvOverlap)));
    if (!gltfMesh.primitives.empty())
        out.normalTexture = materialNormals(asset, gltfMesh.primitives.front(), out.warnings);
    return out;
}

Status loadMirrorBody(MirrorDesc& mirror) {
    const MirrorMeshSource& source = *mirror.meshSource;
    auto loaded = loadMirrorMesh(source.path, source.node, source.scale);
    if (!loaded) return loaded.error();
    auto mesh = std::make_shared<const MirrorMesh>(std::move(loaded).value());
    const glm::mat4 model = mirrorModel(mirror);
    const glm::vec3 localCentre = 0.5f * (mesh->boundsMin + mesh->boundsMax);
    mirror.center = source.captureCenter ? *source.captureCenter : glm::vec3(model * glm::vec4(localCentre, 1.0f));
    float reach = 0.0f;
    for (const Vertex& v : mesh->mesh.vertices)
        reach = std::max(reach, glm::distance(glm::vec3(model * glm::vec4(v.position, 1.0f)), mirror.center));
    mirror.radius = reach;
    mirror.mesh = std::move(mesh);
    return Ok{};
}

} // namespace dimple
