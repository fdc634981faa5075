#include "support/gltf_models.h"

#include "core/color.h"
#include "scene/gltf_file.h"
#include "support/temp_dir.h"

#include <algorithm>
#include <stdexcept>

namespace dimple::test {

int addUnlitMaterial(GltfBuilder& b, glm::vec3 srgb) {
    const glm::vec3 linear = srgbToLinear(srgb);
    b.json["materials"].push_back(
        {{"pbrMetallicRoughness", {{"baseColorFactor", {linear.r, linear.g, linear.b, 1.0f}}}},
         {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}});
    nlohmann::json& used = b.json["extensionsUsed"];
    if (std::find(used.begin(), used.end(), "KHR_materials_unlit") == used.end()) used.push_back("KHR_materials_unlit");
    return int(b.json["materials"].size()) - 1;
}

int addPbrMaterial(GltfBuilder& b, glm::vec3 linear, float metallic, float roughness, bool doubleSided) {
    b.json["materials"].push_back({{"pbrMetallicRoughness",
                                    {{"baseColorFactor", {linear.r, linear.g, linear.b, 1.0f}},
                                     {"metallicFactor", metallic},
                                     {"roughnessFactor", roughness}}},
                                   {"doubleSided", doubleSided}});
    return int(b.json["materials"].size()) - 1;
}

int addMesh(GltfBuilder& b, const Mesh& mesh, int material) {
    std::vector<float> positions, normals;
    for (const Vertex& v : mesh.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
    }
    const int m =
        b.addMesh({{"POSITION", b.addPositions(positions)}, {"NORMAL", b.addAccessor(normals, "VEC3", kGlFloat)}},
                  b.addAccessor(mesh.indices, "SCALAR", kGlUnsignedInt));
    b.json["meshes"][std::size_t(m)]["primitives"][0]["material"] = material;
    return m;
}

int addTexturedSquare(GltfBuilder& b, int material, const Image16& image, const nlohmann::json& sampler,
                      const nlohmann::json& attributes) {
    b.json["images"] = {{{"bufferView", b.addView(encodePng(image, 8))}, {"mimeType", "image/png"}}};
    b.json["samplers"] = {sampler};
    b.json["textures"] = {{{"source", 0}, {"sampler", 0}}};
    b.json["materials"][std::size_t(material)]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    nlohmann::json all = attributes;
    all["POSITION"] = b.addPositions({-1, 1, 0, -1, -1, 0, 1, -1, 0, 1, 1, 0});
    all["TEXCOORD_0"] = b.addAccessor(std::vector<float>{0, 0, 0, 1, 1, 1, 1, 0}, "VEC2", kGlFloat);
    const int mesh =
        b.addMesh(all, b.addAccessor(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", kGlUnsignedShort));
    b.json["meshes"][std::size_t(mesh)]["primitives"][0]["material"] = material;
    return mesh;
}

void addTextureTransform(GltfBuilder& b, int material, const nlohmann::json& transform) {
    b.json["materials"][std::size_t(material)]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        {"KHR_texture_transform", transform}};
    b.json["extensionsUsed"].push_back("KHR_texture_transform");
}

std::shared_ptr<const GltfAsset> loadBuilt(const GltfBuilder& b, const std::string& name) {
    const TempDir dir;
    const std::string path = dir.file(name);
    b.write(path, true);
    Result<GltfAsset> asset = loadGltf(path);
    if (!asset) throw std::runtime_error(asset.error().message);
    return std::make_shared<const GltfAsset>(std::move(*asset));
}

} // namespace dimple::test
