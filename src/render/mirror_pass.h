#pragma once
// Draws the mirror: each pixel reflects the view ray about the normal-mapped
// normal and looks the reflection up in the captured environment, either in
// the bare reflected direction (the seed's centre approximation) or by
// tracing the ray from the real surface point against the stored distances.
//
// The corrected trace runs at reduced rate first: once per block of
// searchScale pixels a side, into a small target of its own, which the
// shading pass then reads (shaders/corrected_reflection.glsl says how, and
// where a pixel still searches itself). It was half the pass in a close-up.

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

// Pixels a side of a block that shares one corrected search.
inline constexpr int kMirrorSearchScale = 2;

// What both mirror passes (the sphere's, MirrorMeshPass) read: the view,
// the mirror's block (written into `uniforms`), its cube, its distances and
// its normal map.
void bindMirrorInputs(const View& view, const gl::UniformSlots<ViewBlock>& views, GLuint uniforms,
                      const MirrorBlock& block, GLuint environment, GLuint distances, GLuint normalMap);

class MirrorPass {
public:
    // searchScale 1: every pixel searches itself, no reduced-rate pass.
    explicit MirrorPass(int searchScale = kMirrorSearchScale);

    // Draws into `target`, a frame of `size`. False, drawing nothing, with
    // the eye inside the sphere.
    bool draw(const View& view, const gl::UniformSlots<ViewBlock>& views, const MirrorBlock& block, GLuint environment,
              GLuint distances, GLuint normalMap, GLuint target, glm::ivec2 size, FrameStats& stats);

private:
    void search(glm::ivec2 size, FrameStats& stats);
    void drawQuad(GLuint program, FrameStats& stats);

    int searchScale_;
    gl::VertexArray emptyVao_;
    gl::Program program_;
    gl::Program correctedProgram_;
    gl::Program searchProgram_;
    gl::Buffer uniforms_;
    glm::ivec2 searchSize_{0, 0};
    gl::Texture searchHits_;
    gl::Framebuffer searchTarget_;
};

MirrorBlock mirrorBlock(const MirrorParams& mirror, ReflectionMode mode, MirrorView mirrorView);

} // namespace dimple::render
