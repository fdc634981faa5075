#include "scene/mirror_export.h"

#include "core/atomic_file.h"
#include "scene/png_image.h"

#include "scene/tiny_gltf_config.h"

#include <cmath>
#include <sstream>

namespace dimple {
namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class Writer {
public:
    tinygltf::Model model;

    Writer() { model.buffers.emplace_back(); }

    int view(const void* data, std::size_t bytes, int target) {
        std::vector<unsigned char>& buffer = model.buffers[0].data;
        buffer.resize((buffer.size() + 3) & ~std::size_t(3), 0); // glTF aligns accessors to their component size
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.size();
        v.byteLength = bytes;
        v.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), p, p + bytes);
        model.bufferViews.push_back(v);
        return int(model.bufferViews.size()) - 1;
    }

    template <typename T>
    int accessor(const std::vector<T>& values, int type, int componentType, int components, int target) {
        tinygltf::Accessor a;
        a.bufferView = view(values.data(), values.size() * sizeof(T), target);
        a.componentType = componentType;
        a.type = type;
        a.count = values.size() * sizeof(T) / (sizeof(float) * std::size_t(components));
        model.accessors.push_back(a);
        return int(model.accessors.size()) - 1;
    }
};

// glTF wants unit normals and tangents with a sign of exactly +-1; the
// validator counts anything else as an error.
glm::vec3 unit(glm::vec3 v, glm::vec3 fallback) {
    const float length = glm::length(v);
    return length > 1e-12f && std::isfinite(length) ? v / length : fallback;
}

// 8 bits a channel, as the glTF normal textures other tools read; rows top
// to bottom (the map's run bottom to top).
std::vector<std::uint8_t> normalPng(const NormalMapImage& map) {
    Image16 image;
    image.width = map.width;
    image.height = map.height;
    image.channels = 3;
    image.pixels.resize(std::size_t(map.width) * std::size_t(map.height) * 3);
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const glm::vec3 n =
                unit(glm::vec3(map.texels[std::size_t(map.height - 1 - y) * std::size_t(map.width) + std::size_t(x)]),
                     glm::vec3(0, 0, 1));
            for (int c = 0; c < 3; ++c)
                image.pixels[(std::size_t(y) * std::size_t(map.width) + std::size_t(x)) * 3 + std::size_t(c)] =
                    std::uint16_t(std::lround((n[c] * 0.5f + 0.5f) * 255.0f) * 257);
        }
    return encodePng(image, 8);
}

} // namespace

Result<std::vector<std::uint8_t>> encodeMirrorGlb(const Mesh& mesh, const glm::mat4& placement,
                                                  const NormalMapImage& map) {
    std::vector<float> positions, normals, tangents, uvs;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 n = unit(v.normal, glm::vec3(0, 0, 1));
        glm::vec3 t = unit(glm::vec3(v.tangent) - n * glm::dot(n, glm::vec3(v.tangent)), glm::vec3(0));
        if (t == glm::vec3(0))
            t = unit(glm::cross(std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0), n), {1, 0, 0});
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {n.x, n.y, n.z});
        tangents.insert(tangents.end(), {t.x, t.y, t.z, v.tangent.w < 0.0f ? -1.0f : 1.0f});
        uvs.insert(uvs.end(), {v.uv.x, 1.0f - v.uv.y});
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    Writer w;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const int position = w.accessor(positions, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, 3, kArrayBuffer);
    w.model.accessors[std::size_t(position)].minValues = {lo.x, lo.y, lo.z};
    w.model.accessors[std::size_t(position)].maxValues = {hi.x, hi.y, hi.z};
    primitive.attributes["POSITION"] = position;
    primitive.attributes["NORMAL"] =
        w.accessor(normals, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, 3, kArrayBuffer);
    primitive.attributes["TANGENT"] =
        w.accessor(tangents, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT, 4, kArrayBuffer);
    primitive.attributes["TEXCOORD_0"] =
        w.accessor(uvs, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT, 2, kArrayBuffer);
    tinygltf::Accessor indices;
    indices.bufferView = w.view(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = mesh.indices.size();
    w.model.accessors.push_back(indices);
    primitive.indices = int(w.model.accessors.size()) - 1;
    primitive.material = 0;

    const std::vector<std::uint8_t> png = normalPng(map);
    tinygltf::Image image;
    image.name = "dented normal map";
    image.mimeType = "image/png";
    image.bufferView = w.view(png.data(), png.size(), 0);
    w.model.bufferViews.back().target = 0;
    w.model.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    w.model.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = 0;
    texture.sampler = 0;
    w.model.textures.push_back(texture);

    tinygltf::Material material;
    material.name = "mirror";
    material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 1.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.0;
    material.normalTexture.index = 0;
    w.model.materials.push_back(material);

    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "mirror";
    gltfMesh.primitives.push_back(primitive);
    w.model.meshes.push_back(gltfMesh);
    tinygltf::Node node;
    node.name = "mirror";
    node.mesh = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) node.matrix.push_back(placement[c][r]);
    w.model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    w.model.scenes.push_back(scene);
    w.model.defaultScene = 0;
    w.model.asset.version = "2.0";
    w.model.asset.generator = "dimple";
    w.model.buffers[0].data.resize((w.model.buffers[0].data.size() + 3) & ~std::size_t(3), 0);

    std::ostringstream out;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&w.model, out, false, true))
        return Error{"the glTF writer refused the mirror's model"};
    const std::string bytes = out.str();
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

Status saveMirrorGlb(const std::string& path, const Mesh& mesh, const glm::mat4& placement, const NormalMapImage& map) {
    auto bytes = encodeMirrorGlb(mesh, placement, map);
    if (!bytes) return Error{path + ": " + bytes.error().message};
    return writeFileAtomic(path, *bytes);
}

} // namespace dimple
