#include "scene/gltf_file.h"

#include "core/read_file.h"
#include "scene/gltf_accessor.h"
#include "scene/gltf_image.h"
#include "scene/gltf_preflight.h"
#include "scene/gltf_primitive.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream> // tinygltf's writer needs it even without its file system
#include <map>

// tinygltf is compiled here, and only here (scene/tiny_gltf_config.h says how).
#define TINYGLTF_IMPLEMENTATION
#include "scene/tiny_gltf_config.h"

namespace dimple {
namespace {

struct Invalid {
    std::string where, what;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw Invalid{where, what}; }

// What tinygltf's callbacks see: the files preflightGltf read, and each
// image's encoded bytes, kept to decode afterwards with our own limits.
struct Loading {
    const GltfFiles* files;
    std::map<int, std::vector<std::uint8_t>> encodedImages;
};

bool fileWasRead(const std::string& name, void* user) { return static_cast<Loading*>(user)->files->count(name) != 0; }

std::string keepPath(const std::string& path, void*) { return path; }

bool readFileThatWasRead(std::vector<unsigned char>* out, std::string* err, const std::string& name, void* user) {
    const GltfFiles& files = *static_cast<Loading*>(user)->files;
    const auto it = files.find(name);
    if (it == files.end()) {
        *err = "refused: not a file the asset's JSON names";
        return false;
    }
    *out = it->second;
    return true;
}

bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "dimple does not write glTF files";
    return false;
}

bool keepEncodedImage(tinygltf::Image*, const int index, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void* user) {
    static_cast<Loading*>(user)->encodedImages[index].assign(bytes, bytes + std::max(size, 0));
    return true;
}

int componentsOf(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0; // matrices: no attribute dimple reads is one
    }
}

template <typename T> std::string indexProblem(int index, const std::vector<T>& list, const char* what) {
    return fmt::format("{} is not one of the {} {}", index, list.size(), what);
}

class Converter {
public:
    Converter(const tinygltf::Model& model, Loading& loading, const GltfLimits& limits)
        : model_(model), loading_(loading), limits_(limits) {}

    GltfAsset run() {
        for (std::size_t i = 0; i < model_.images.size(); ++i) asset_.images.push_back(image(int(i)));
        for (std::size_t i = 0; i < model_.textures.size(); ++i) asset_.textures.push_back(texture(int(i)));
        for (std::size_t i = 0; i < model_.materials.size(); ++i) asset_.materials.push_back(material(int(i)));
        for (std::size_t i = 0; i < model_.meshes.size(); ++i) asset_.meshes.push_back(mesh(int(i)));
        placeScene();
        warnIgnored();
        return std::move(asset_);
    }

private:
    const tinygltf::Model& model_;
    Loading& loading_;
    const GltfLimits& limits_;
    GltfAsset asset_;
    int morphTargets_ = 0;
    std::map<int, bool> imageIsColor_; // image -> used as sRGB colour (true) or linear data (false)

    std::span<const std::uint8_t> viewBytes(int index, const std::string& where) const {
        if (index < 0 || std::size_t(index) >= model_.bufferViews.size())
            fail(where, indexProblem(index, model_.bufferViews, "bufferViews"));
        const tinygltf::BufferView& view = model_.bufferViews[std::size_t(index)];
        if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
            fail(fmt::format("bufferViews[{}].buffer", index), indexProblem(view.buffer, model_.buffers, "buffers"));
        const auto& data = model_.buffers[std::size_t(view.buffer)].data;
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
            fail(fmt::format("bufferViews[{}]", index), "reaches past the end of its buffer");
        return std::span(data).subspan(view.byteOffset, view.byteLength);
    }

    GltfAccessorData accessorData(int index, const std::string& where) const {
        if (index < 0 || std::size_t(index) >= model_.accessors.size())
            fail(where, indexProblem(index, model_.accessors, "accessors"));
        const tinygltf::Accessor& a = model_.accessors[std::size_t(index)];
        const std::string self = fmt::format("accessors[{}]", index);
        if (a.count > limits_.maxAccessorElements)
            fail(self + ".count",
                 fmt::format("{} elements; the most allowed is {}", a.count, limits_.maxAccessorElements));
        GltfAccessorData data;
        if (a.bufferView >= 0) {
            data.view = viewBytes(a.bufferView, self + ".bufferView");
            data.hasView = true;
            data.byteStride = model_.bufferViews[std::size_t(a.bufferView)].byteStride;
        }
        data.byteOffset = a.byteOffset;
        data.component = a.componentType;
        data.components = componentsOf(a.type);
        data.normalized = a.normalized;
        data.count = a.count;
        if (a.sparse.isSparse) {
            const auto& s = a.sparse;
            if (s.count < 0 || s.indices.byteOffset < 0 || s.values.byteOffset < 0)
                fail(self + ".sparse", "counts and offsets must not be negative");
            data.sparse = GltfSparse{std::size_t(s.count),
                                     viewBytes(s.indices.bufferView, self + ".sparse.indices.bufferView"),
                                     std::size_t(s.indices.byteOffset),
                                     s.indices.componentType,
                                     viewBytes(s.values.bufferView, self + ".sparse.values.bufferView"),
                                     std::size_t(s.values.byteOffset)};
        }
        return data;
    }

    // An attribute of Vec's width (or, for COLOR_0, VEC3 or VEC4) with one element per vertex.
    template <typename Vec>
    std::vector<Vec> attribute(const tinygltf::Primitive& p, const char* name, const std::string& where,
                               std::size_t vertices) const {
        const auto it = p.attributes.find(name);
        if (it == p.attributes.end()) return {};
        const std::string at = where + ".attributes." + name;
        const GltfAccessorData data = accessorData(it->second, at);
        const int width = data.components;
        const bool color = std::string_view(name) == "COLOR_0";
        if (width != Vec::length() && !(color && width == 3))
            fail(at, fmt::format("must be VEC{}{}", Vec::length(), color ? " or VEC3" : ""));
        if (vertices != 0 && data.count != vertices)
            fail(at, fmt::format("{} elements; POSITION has {}", data.count, vertices));
        const Result<std::vector<float>> values = readAccessorFloats(data, fmt::format("accessors[{}]", it->second));
        if (!values) fail(at, values.error().message);
        std::vector<Vec> out(data.count, Vec(1.0f));
        for (std::size_t e = 0; e < out.size(); ++e)
            for (int c = 0; c < width; ++c) out[e][c] = (*values)[e * std::size_t(width) + std::size_t(c)];
        return out;
    }

    std::optional<GltfPrimitive> primitive(const tinygltf::Primitive& p, const std::string& where) {
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN) fail(where + ".mode", "not a glTF mode");
        if (mode < TINYGLTF_MODE_TRIANGLES) {
            asset_.warnings.push_back(where + ": points and lines are not drawn; skipped");
            return std::nullopt;
        }
        if (!p.targets.empty()) ++morphTargets_;
        if (!p.attributes.count("POSITION")) {
            asset_.warnings.push_back(where + ": no POSITION attribute; skipped");
            return std::nullopt;
        }
        GltfPrimitive out;
        out.positions = attribute<glm::vec3>(p, "POSITION", where, 0);
        for (std::size_t e = 0; e < out.positions.size(); ++e)
            if (!std::isfinite(out.positions[e].x) || !std::isfinite(out.positions[e].y) ||
                !std::isfinite(out.positions[e].z))
                fail(where + ".attributes.POSITION", fmt::format("element {} is not a finite point", e));
        const std::size_t n = out.positions.size();
        out.normals = attribute<glm::vec3>(p, "NORMAL", where, n);
        if (!out.normals.empty()) out.tangents = attribute<glm::vec4>(p, "TANGENT", where, n);
        out.texcoords0 = attribute<glm::vec2>(p, "TEXCOORD_0", where, n);
        out.texcoords1 = attribute<glm::vec2>(p, "TEXCOORD_1", where, n);
        out.colors = attribute<glm::vec4>(p, "COLOR_0", where, n);
        out.indices = triangulate(GltfMode(mode), sequence(p, where, n));
        if (p.material >= 0 && std::size_t(p.material) >= model_.materials.size())
            fail(where + ".material", indexProblem(p.material, model_.materials, "materials"));
        out.material = p.material;
        if (out.normals.empty()) giveFlatNormals(out);
        computeBounds(out);
        return out;
    }

    std::vector<std::uint32_t> sequence(const tinygltf::Primitive& p, const std::string& where, std::size_t n) const {
        if (p.indices < 0) {
            std::vector<std::uint32_t> all(n);
            for (std::size_t i = 0; i < n; ++i) all[i] = std::uint32_t(i);
            return all;
        }
        const std::string at = where + ".indices";
        Result<std::vector<std::uint32_t>> indices =
            readAccessorIndices(accessorData(p.indices, at), fmt::format("accessors[{}]", p.indices));
        if (!indices) fail(at, indices.error().message);
        for (std::size_t e = 0; e < indices->size(); ++e)
            if ((*indices)[e] >= n)
                fail(at, fmt::format("element {} is {}, at or past the {} vertices", e, (*indices)[e], n));
        return std::move(*indices);
    }

    GltfMesh mesh(int index) {
        const tinygltf::Mesh& m = model_.meshes[std::size_t(index)];
        GltfMesh out;
        out.name = m.name;
        for (std::size_t i = 0; i < m.primitives.size(); ++i)
            if (auto p = primitive(m.primitives[i], fmt::format("meshes[{}].primitives[{}]", index, i)))
                out.primitives.push_back(std::move(*p));
        return out;
    }

    GltfImage image(int index) {
        const std::string where = fmt::format("images[{}]", index);
        const auto it = loading_.encodedImages.find(index);
        if (it == loading_.encodedImages.end() || it->second.empty()) fail(where, "its bytes could not be read");
        Result<GltfImage> image = decodeGltfImage(it->second, {limits_.maxImageDimension, limits_.maxImagePixels});
        if (!image) fail(where, image.error().message);
        std::vector<std::uint8_t>().swap(it->second);
        return std::move(*image);
    }

    static GltfWrap wrap(int mode, const std::string& where) {
        switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT: return GltfWrap::Repeat;
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return GltfWrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return GltfWrap::MirroredRepeat;
        default: fail(where, fmt::format("{} is not a glTF wrap mode", mode));
        }
    }

    static GltfFilter filter(int mode, GltfFilter unset, const std::string& where) {
        if (mode == -1) return unset;
        if (mode == TINYGLTF_TEXTURE_FILTER_NEAREST) return GltfFilter::Nearest;
        if (mode == TINYGLTF_TEXTURE_FILTER_LINEAR) return GltfFilter::Linear;
        if (mode < TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
            mode > TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR)
            fail(where, fmt::format("{} is not a glTF filter", mode));
        // The four mipmap filters are consecutive in GL's enum and in ours.
        return GltfFilter(int(GltfFilter::NearestMipmapNearest) + mode -
                          TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST);
    }

    GltfTexture texture(int index) const {
        const tinygltf::Texture& t = model_.textures[std::size_t(index)];
        const std::string where = fmt::format("textures[{}]", index);
        GltfTexture out;
        if (t.source >= 0 && std::size_t(t.source) >= model_.images.size())
            fail(where + ".source", indexProblem(t.source, model_.images, "images"));
        out.image = t.source;
        if (t.sampler < 0) return out;
        if (std::size_t(t.sampler) >= model_.samplers.size())
            fail(where + ".sampler", indexProblem(t.sampler, model_.samplers, "samplers"));
        const tinygltf::Sampler& s = model_.samplers[std::size_t(t.sampler)];
        const std::string at = fmt::format("samplers[{}]", t.sampler);
        const GltfSampler defaults;
        out.sampler.magFilter = filter(s.magFilter, defaults.magFilter, at + ".magFilter");
        out.sampler.minFilter = filter(s.minFilter, defaults.minFilter, at + ".minFilter");
        if (out.sampler.magFilter != GltfFilter::Nearest && out.sampler.magFilter != GltfFilter::Linear)
            fail(at + ".magFilter", "must be NEAREST or LINEAR");
        out.sampler.wrapS = wrap(s.wrapS, at + ".wrapS");
        out.sampler.wrapT = wrap(s.wrapT, at + ".wrapT");
        return out;
    }

    static float number(const tinygltf::Value& v, float otherwise) {
        return v.IsNumber() ? float(v.GetNumberAsDouble()) : otherwise;
    }
    static glm::vec2 pair(const tinygltf::Value& v, glm::vec2 otherwise) {
        if (!v.IsArray() || v.ArrayLen() != 2) return otherwise;
        return {number(v.Get(0), otherwise.x), number(v.Get(1), otherwise.y)};
    }

    // One texture use: `index` and `texCoord` from the material, then KHR_texture_transform.
    GltfTextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions, bool color,
                              const std::string& where) {
        GltfTextureRef ref;
        if (index < 0) return ref;
        if (std::size_t(index) >= model_.textures.size())
            fail(where + ".index", indexProblem(index, model_.textures, "textures"));
        ref.texture = index;
        ref.texCoord = texCoord;
        if (const auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
            const tinygltf::Value& t = it->second;
            ref.offset = pair(t.Get("offset"), ref.offset);
            ref.rotation = number(t.Get("rotation"), 0.0f);
            ref.scale = pair(t.Get("scale"), ref.scale);
            if (t.Get("texCoord").IsInt()) ref.texCoord = t.Get("texCoord").GetNumberAsInt();
        }
        if (ref.texCoord != 0 && ref.texCoord != 1) {
            asset_.warnings.push_back(
                fmt::format("{}.texCoord: TEXCOORD_{} is not read; TEXCOORD_0 is used instead", where, ref.texCoord));
            ref.texCoord = 0;
        }
        noteImageUse(model_.textures[std::size_t(index)].source, color);
        return ref;
    }

    void noteImageUse(int image, bool color) {
        if (image < 0) return;
        const auto [it, first] = imageIsColor_.emplace(image, color);
        if (!first && it->second != color)
            asset_.warnings.push_back(fmt::format(
                "images[{}]: used both as colour (sRGB) and as data (linear); it is read as colour", image));
        it->second = it->second || color;
        asset_.images[std::size_t(image)].srgb = it->second;
    }

    template <int N> static glm::vec<N, float> factor(const std::vector<double>& v, glm::vec<N, float> otherwise) {
        if (v.size() != std::size_t(N)) return otherwise;
        for (int c = 0; c < N; ++c) otherwise[c] = float(v[std::size_t(c)]);
        return otherwise;
    }

    GltfMaterial material(int index) {
        const tinygltf::Material& m = model_.materials[std::size_t(index)];
        const std::string where = fmt::format("materials[{}]", index);
        const auto& pbr = m.pbrMetallicRoughness;
        GltfMaterial out;
        out.name = m.name;
        out.baseColorFactor = factor<4>(pbr.baseColorFactor, out.baseColorFactor);
        out.baseColorTexture =
            textureRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions, true,
                       where + ".pbrMetallicRoughness.baseColorTexture");
        out.metallicFactor = float(pbr.metallicFactor);
        out.roughnessFactor = float(pbr.roughnessFactor);
        out.metallicRoughnessTexture = textureRef(
            pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
            pbr.metallicRoughnessTexture.extensions, false, where + ".pbrMetallicRoughness.metallicRoughnessTexture");
        out.normalTexture = textureRef(m.normalTexture.index, m.normalTexture.texCoord, m.normalTexture.extensions,
                                       false, where + ".normalTexture");
        out.normalScale = float(m.normalTexture.scale);
        out.occlusionTexture = textureRef(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                          m.occlusionTexture.extensions, false, where + ".occlusionTexture");
        out.occlusionStrength = float(m.occlusionTexture.strength);
        out.emissiveFactor = factor<3>(m.emissiveFactor, out.emissiveFactor);
        out.emissiveTexture = textureRef(m.emissiveTexture.index, m.emissiveTexture.texCoord,
                                         m.emissiveTexture.extensions, true, where + ".emissiveTexture");
        if (m.alphaMode == "MASK")
            out.alphaMode = GltfAlphaMode::Mask;
        else if (m.alphaMode == "BLEND")
            out.alphaMode = GltfAlphaMode::Blend;
        else if (m.alphaMode != "OPAQUE")
            fail(where + ".alphaMode", "'" + m.alphaMode + "' is not OPAQUE, MASK or BLEND");
        out.alphaCutoff = float(m.alphaCutoff);
        out.doubleSided = m.doubleSided;
        out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
        return out;
    }

    static glm::mat4 localMatrix(const tinygltf::Node& n, const std::string& where) {
        const auto check = [&](const std::vector<double>& v, std::size_t size, const char* key) {
            if (!v.empty() && v.size() != size) fail(where + "." + key, fmt::format("must have {} numbers", size));
            if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
                fail(where + "." + key, "must be finite numbers");
        };
        check(n.matrix, 16, "matrix");
        check(n.translation, 3, "translation");
        check(n.rotation, 4, "rotation");
        check(n.scale, 3, "scale");
        if (!n.matrix.empty()) {
            glm::mat4 m;
            for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(n.matrix[std::size_t(i)]);
            return m;
        }
        const glm::vec3 t = factor<3>(n.translation, glm::vec3(0.0f)), s = factor<3>(n.scale, glm::vec3(1.0f));
        const glm::vec4 r = factor<4>(n.rotation, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)); // x, y, z, w
        if (glm::length(r) == 0.0f) fail(where + ".rotation", "a zero quaternion is no rotation");
        const glm::quat q = glm::normalize(glm::quat(r.w, r.x, r.y, r.z));
        return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), s);
    }

    // The roots: the default scene's, else the first scene's, else every node no node has as a child.
    std::vector<int> roots() {
        if (!model_.scenes.empty()) {
            asset_.scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(asset_.scene) >= model_.scenes.size())
                fail("scene", indexProblem(asset_.scene, model_.scenes, "scenes"));
            return model_.scenes[std::size_t(asset_.scene)].nodes;
        }
        std::vector<bool> isChild(model_.nodes.size());
        for (const tinygltf::Node& n : model_.nodes)
            for (const int c : n.children)
                if (c >= 0 && std::size_t(c) < isChild.size()) isChild[std::size_t(c)] = true;
        std::vector<int> all;
        for (std::size_t i = 0; i < isChild.size(); ++i)
            if (!isChild[i]) all.push_back(int(i));
        return all;
    }

    // Depth first with a stack of its own: a file may chain nodes deeper than the call stack goes.
    void placeScene() {
        std::vector<bool> placed(model_.nodes.size());
        for (const tinygltf::Node& n : model_.nodes) asset_.nodeNames.push_back(n.name);
        std::vector<std::pair<int, glm::mat4>> stack;
        const std::vector<int> rootNodes = roots();
        for (auto it = rootNodes.rbegin(); it != rootNodes.rend(); ++it) stack.emplace_back(*it, glm::mat4(1.0f));
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            if (index < 0 || std::size_t(index) >= model_.nodes.size())
                fail("nodes", indexProblem(index, model_.nodes, "nodes") + " (named as a scene's node or a child)");
            const std::string where = fmt::format("nodes[{}]", index);
            if (placed[std::size_t(index)]) fail(where, "is placed twice: nodes must form trees, without cycles");
            placed[std::size_t(index)] = true;
            const tinygltf::Node& n = model_.nodes[std::size_t(index)];
            const glm::mat4 world = parent * localMatrix(n, where);
            place(n, index, world, where);
            for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.emplace_back(*c, world);
        }
        asset_.boundsMin = glm::vec3(INFINITY);
        asset_.boundsMax = glm::vec3(-INFINITY);
        for (const GltfInstance& instance : asset_.instances)
            for (const GltfPrimitive& p : asset_.meshes[std::size_t(instance.mesh)].primitives)
                for (int corner = 0; corner < 8; ++corner) {
                    const glm::vec3 local(corner & 1 ? p.boundsMax.x : p.boundsMin.x,
                                          corner & 2 ? p.boundsMax.y : p.boundsMin.y,
                                          corner & 4 ? p.boundsMax.z : p.boundsMin.z);
                    const glm::vec3 w(instance.world * glm::vec4(local, 1.0f));
                    asset_.boundsMin = glm::min(asset_.boundsMin, w);
                    asset_.boundsMax = glm::max(asset_.boundsMax, w);
                }
        if (asset_.boundsMin.x > asset_.boundsMax.x) asset_.boundsMin = asset_.boundsMax = glm::vec3(0.0f);
    }

    void place(const tinygltf::Node& n, int index, const glm::mat4& world, const std::string& where) {
        if (n.mesh >= 0) {
            if (std::size_t(n.mesh) >= model_.meshes.size())
                fail(where + ".mesh", indexProblem(n.mesh, model_.meshes, "meshes"));
            asset_.instances.push_back({n.mesh, index, world, glm::determinant(glm::mat3(world)) < 0.0f});
        }
        if (n.camera >= 0) placeCamera(n.camera, index, world, where);
        if (const auto it = n.extensions.find("KHR_lights_punctual"); it != n.extensions.end()) {
            const tinygltf::Value& light = it->second.Get("light");
            if (!light.IsInt()) fail(where + ".extensions.KHR_lights_punctual.light", "must be a light's index");
            placeLight(light.GetNumberAsInt(), index, world, where);
        }
    }

    void placeCamera(int camera, int node, const glm::mat4& world, const std::string& where) {
        if (std::size_t(camera) >= model_.cameras.size())
            fail(where + ".camera", indexProblem(camera, model_.cameras, "cameras"));
        const tinygltf::Camera& c = model_.cameras[std::size_t(camera)];
        const std::string at = fmt::format("cameras[{}]", camera);
        if (c.type != "perspective") {
            asset_.warnings.push_back(fmt::format(
                "{} (nodes[{}]): only perspective cameras are used; this '{}' one is skipped", at, node, c.type));
            return;
        }
        const auto& p = c.perspective;
        if (!(p.yfov > 0.0 && p.yfov < M_PI)) fail(at + ".perspective.yfov", "must be between 0 and pi radians");
        if (!(p.znear > 0.0)) fail(at + ".perspective.znear", "must be greater than 0");
        asset_.cameras.push_back({camera, node, world, float(p.yfov), float(std::max(p.aspectRatio, 0.0)),
                                  float(p.znear), float(std::max(p.zfar, 0.0))});
    }

    void placeLight(int light, int node, const glm::mat4& world, const std::string& where) {
        if (light < 0 || std::size_t(light) >= model_.lights.size())
            fail(where + ".extensions.KHR_lights_punctual.light", indexProblem(light, model_.lights, "lights"));
        const tinygltf::Light& l = model_.lights[std::size_t(light)];
        const std::string at = fmt::format("extensions.KHR_lights_punctual.lights[{}]", light);
        GltfLight out;
        out.light = light;
        out.node = node;
        if (l.type == "directional")
            out.type = GltfLightType::Directional;
        else if (l.type == "spot")
            out.type = GltfLightType::Spot;
        else if (l.type != "point")
            fail(at + ".type", "'" + l.type + "' is not directional, point or spot");
        out.color = factor<3>(l.color, out.color);
        out.intensity = float(l.intensity);
        out.range = float(std::max(l.range, 0.0));
        out.innerConeAngle = float(l.spot.innerConeAngle);
        out.outerConeAngle = float(l.spot.outerConeAngle);
        out.position = glm::vec3(world[3]);
        const glm::vec3 direction = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
        if (!(glm::length(direction) > 0.0f)) fail(where, "its transform leaves the light no direction");
        out.direction = glm::normalize(direction);
        asset_.lights.push_back(out);
    }

    void warnIgnored() {
        std::vector<std::string> ignored;
        const auto count = [&](std::size_t n, const char* one, const char* many) {
            if (n > 0) ignored.push_back(fmt::format("{} {}", n, n == 1 ? one : many));
        };
        count(model_.skins.size(), "skin", "skins");
        count(model_.animations.size(), "animation", "animations");
        count(std::size_t(morphTargets_), "primitive's morph targets", "primitives' morph targets");
        if (!ignored.empty()) asset_.warnings.push_back(fmt::format("ignored: {}", fmt::join(ignored, ", ")));
    }
};

// tinygltf's errors end in newlines and may be several; the first says enough.
std::string firstLine(std::string text) {
    text = text.substr(0, text.find('\n'));
    while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
    return text.empty() ? "tinygltf could not read it" : text;
}

} // namespace

Result<GltfAsset> decodeGltf(std::span<const std::uint8_t> bytes, GltfFormat format, const std::string& source,
                             const std::string& folder, const GltfLimits& limits) {
    GltfContainer container;
    if (format == GltfFormat::Binary) {
        Result<GltfContainer> split = splitGlb(bytes);
        if (!split) return Error{source + ": " + split.error().message};
        container = *split;
    } else {
        container.json = {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
    }
    const std::uint64_t used = bytes.size();
    Result<GltfFiles> files = preflightGltf(container, folder, limits.maxBytes - std::min(used, limits.maxBytes));
    if (!files) return Error{source + ": " + files.error().message};

    Loading loading{&*files, {}};
    tinygltf::TinyGLTF parser;
    parser.SetFsCallbacks({fileWasRead, keepPath, readFileThatWasRead, writeNothing, &loading});
    parser.SetImageLoader(keepEncodedImage, &loading);
    tinygltf::Model model;
    std::string err, warn;
    try {
        const bool ok = format == GltfFormat::Binary
                            ? parser.LoadBinaryFromMemory(&model, &err, &warn, container.glb.data(),
                                                          unsigned(container.glb.size()), "")
                            : parser.LoadASCIIFromString(&model, &err, &warn, container.json.data(),
                                                         unsigned(container.json.size()), "");
        if (!ok) return Error{source + ": " + (format == GltfFormat::Binary ? "GLB" : "JSON") + ": " + firstLine(err)};
        return Converter(model, loading, limits).run();
    } catch (const Invalid& invalid) {
        return Error{source + ": " + invalid.where + ": " + invalid.what};
    } catch (const std::exception& e) {
        // tinygltf throws through nlohmann on some malformed values, and
        // std::vector::at on empty images.
        return Error{source + ": JSON: " + e.what()};
    }
}

Result<GltfAsset> loadGltf(const std::string& path, const GltfLimits& limits) {
    Result<std::vector<std::uint8_t>> bytes = readWholeFile(path, limits.maxBytes);
    if (!bytes) return bytes.error();
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    const GltfFormat format = extension == ".glb" ? GltfFormat::Binary : GltfFormat::Json;
    const std::string folder = std::filesystem::path(path).parent_path().string();
    return decodeGltf(*bytes, format, path, folder.empty() ? "." : folder, limits);
}

} // namespace dimple
