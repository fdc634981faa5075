#pragma once
// glTF models for test scenes: meshes and materials added to a GltfBuilder,
// and the file it makes read back through the project's own loader, so a
// test scene holds exactly what a user's file would give dimple.

#include "scene/gltf_asset.h"
#include "scene/mesh.h"
#include "scene/png_image.h"
#include "support/gltf_builder.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>

namespace dimple::test {

// KHR_materials_unlit showing `srgb` (converted to glTF's linear factor).
int addUnlitMaterial(GltfBuilder& b, glm::vec3 srgb);
// The metallic-roughness material; `linear` is the base colour factor as the file holds it.
int addPbrMaterial(GltfBuilder& b, glm::vec3 linear, float metallic, float roughness, bool doubleSided = false);

// The mesh's positions, normals and triangles as one primitive with `material`; returns the mesh index.
int addMesh(GltfBuilder& b, const Mesh& mesh, int material);

// A square from (-1, -1, 0) to (1, 1, 0) facing +Z, uv (0, 0) at its top
// left, its material's base colour texture `image` (written as a PNG)
// through `sampler` (a glTF sampler object); `attributes` adds to its
// POSITION and TEXCOORD_0. Returns the mesh; the file's only texture is 0.
int addTexturedSquare(GltfBuilder& b, int material, const Image16& image, const nlohmann::json& sampler,
                      const nlohmann::json& attributes = nlohmann::json::object());

// KHR_texture_transform (offset, rotation, scale) on the material's base colour texture.
void addTextureTransform(GltfBuilder& b, int material, const nlohmann::json& transform);

// The file the builder makes, written as a GLB and loaded as dimple loads
// one; throws std::runtime_error with the loader's message if it refuses it.
std::shared_ptr<const GltfAsset> loadBuilt(const GltfBuilder& b, const std::string& name = "built.glb");

} // namespace dimple::test
