#pragma once
// Draws the mirror: each pixel reflects the view ray about the normal-mapped
// normal and looks the reflection up in the captured environment, either in
// the bare reflected direction (the seed's centre approximation) or by
// tracing the ray from the real surface point against the stored distances.

#include "gl/object.h"
#include "render/frame.h"

namespace dimple::render {

struct MirrorParams {
    glm::mat4 model; // object -> world
    glm::vec3 captureCenter;
    float radius;
    float reflectance;
    float tint;
};

class MirrorPass {
public:
    MirrorPass();

    // False, drawing nothing, with the eye inside the sphere.
    bool draw(const View& view, const gl::UniformSlots<ViewBlock>& views, const MirrorBlock& block, GLuint environment,
              GLuint distances, GLuint normalMap, FrameStats& stats);

private:
    gl::VertexArray emptyVao_;
    gl::Program program_;
    gl::Buffer uniforms_;
};

MirrorBlock mirrorBlock(const MirrorParams& mirror, ReflectionMode mode, MirrorView mirrorView);

} // namespace dimple::render
