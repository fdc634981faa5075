#pragma once
// Draws a mesh mirror: its triangles, each pixel shaded from the
// interpolated position, normal and tangent as the sphere's pass shades its
// exact surface (render/mirror_pass.h), into the same target and depth.

#include "gl/object.h"
#include "render/frame.h"
#include "render/gpu_mesh.h"

namespace dimple::render {

class MirrorMeshPass {
public:
    MirrorMeshPass();

    void draw(const View& view, const gl::UniformSlots<ViewBlock>& views, const MirrorBlock& block, const GpuMesh& mesh,
              std::size_t indexCount, GLuint environment, GLuint distances, GLuint normalMap, FrameStats& stats);

private:
    gl::Program program_;
    gl::Buffer uniforms_;
};

} // namespace dimple::render
