#pragma once
// Shared by every *_gltest.cpp: one headless context per test process, and a
// check after each test that the GL reported no error (Magnum's
// VERIFY_NO_GL_ERROR, applied to everything).

#include "gl/debug.h"
#include "gl/egl_context.h"
#include "render/renderer.h"
#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <memory>

namespace dimple::test {

class GlTest : public ::testing::Test {
public:
    static void SetUpTestSuite();

protected:
    void SetUp() override;
    void TearDown() override;
};

// The camera a scene file describes.
render::CameraPose sceneCamera(const Scene& scene);
// Where that camera puts a point in a frame of `size` (row 0 at the top),
// worked out with glm apart from the renderer's own matrices.
glm::ivec2 projectToPixel(const Scene& scene, glm::vec3 p, glm::ivec2 size);

struct FrameRequest {
    glm::ivec2 size{320, 180};
    double timeS = 0.0;
    ReflectionMode reflections = ReflectionMode::Corrected;
    render::MirrorView view = render::MirrorView::Shaded;
    int cubeSize = 512;
    bool drawBall = true;
    int samples = 1; // render::Supersampler's, as --samples
};

// A target's pixels, as the image files the tests compare.
RgbImage readImage(const render::RenderTarget& target);
// Renders one frame the way `dimple render` does and reads it back.
RgbImage renderFrame(render::Renderer& renderer, const Scene& scene, const FrameRequest& request);
// Same, with a renderer made for the occasion (flat normal map).
RgbImage renderFrame(const Scene& scene, const FrameRequest& request = {});

} // namespace dimple::test
