#pragma once
// The scene's glTF models as draw data: each primitive of each asset a mesh
// of its own after the built-in ones, each texture uploaded with its
// sampler, each material a MaterialBlock; and every Model object's node
// instances placed each frame. Nodes that share a mesh share its primitives'
// meshes, so they are one instanced draw per view (render/draw_items.h).
//
// Uploaded when Scene::models names other assets, never per frame.

#include "bindings.h"
#include "gl/object.h"
#include "render/draw_items.h"
#include "render/gpu_mesh.h"
#include "scene/gltf_asset.h"
#include "scene/scene.h"

#include <array>
#include <memory>
#include <vector>

namespace dimple::render {

// What a draw of one primitive's mesh binds besides the mesh.
struct ModelMeshBindings {
    std::array<GLuint, MATERIAL_TEXTURES> textures{}; // by TEXTURE_*; 0 where the material has none
};

// A material of the asset as the shader reads it; unlit and metallic-roughness alike.
MaterialBlock materialBlock(const GltfAsset& asset, const GltfMaterial& material);

class SceneModels {
public:
    // Uploads `models` unless they are the assets uploaded last; true when
    // it did, and the meshes changed.
    bool sync(const std::vector<SceneModel>& models);

    // Every model's primitives, in model, mesh, primitive order, with their levels and bindings.
    const std::vector<GpuMesh>& meshes() const { return meshes_; }
    const std::vector<MeshLevels>& levels() const { return levels_; }
    const std::vector<ModelMeshBindings>& bindings() const { return bindings_; }
    // GpuMesh::attachInstanceIndices for every mesh.
    void attachInstanceIndices(GLuint buffer) {
        for (GpuMesh& mesh : meshes_) mesh.attachInstanceIndices(buffer);
    }

    // Appends every Model object's instances, placed at time t, with their
    // models' materials. Mesh indices start at firstMesh.
    void addInstances(FrameObjects& frame, const Scene& scene, double timeS, std::uint32_t firstMesh) const;

    // Milliseconds the uploads took, all of them (glFinish-fenced).
    double uploadMs() const { return uploadMs_; }

private:
    struct Uploaded {
        std::shared_ptr<const GltfAsset> asset;
        std::vector<std::uint32_t> firstPrimitive; // per asset mesh: its first primitive's index in meshes_
        std::vector<MaterialBlock> materials;      // the asset's, then glTF's default material
        std::vector<gl::Texture> textures;         // per asset texture; empty where it names no image
    };
    void upload(const SceneModel& model);

    std::vector<Uploaded> models_;
    std::vector<GpuMesh> meshes_;
    std::vector<MeshLevels> levels_;
    std::vector<ModelMeshBindings> bindings_;
    double uploadMs_ = 0.0;
};

} // namespace dimple::render
