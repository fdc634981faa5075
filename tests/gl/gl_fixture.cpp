#include "gl/gl_fixture.h"

#include "render/supersampler.h"
#include "scene/normal_map_file.h"

#include <glm/gtc/matrix_transform.hpp>

namespace dimple::test {

namespace {
std::unique_ptr<gl::EglContext>& context() {
    static std::unique_ptr<gl::EglContext> c;
    return c;
}
} // namespace

void GlTest::SetUpTestSuite() {
    if (context()) return;
    auto created = gl::EglContext::create(true);
    ASSERT_TRUE(created.ok()) << created.error().message;
    context() = std::move(created).value();
    gl::installDebugOutput();
}

void GlTest::SetUp() {
    ASSERT_TRUE(context()) << "no headless GL context";
    gl::takeDebugErrors();
}

void GlTest::TearDown() {
    const auto errors = gl::takeDebugErrors();
    EXPECT_TRUE(errors.empty()) << "GL error: " << errors.front();
}

render::CameraPose sceneCamera(const Scene& scene) {
    return {scene.camera.position, scene.camera.target - scene.camera.position, scene.camera.fovYDeg};
}

glm::ivec2 projectToPixel(const Scene& scene, glm::vec3 p, glm::ivec2 size) {
    const glm::mat4 view = glm::lookAt(scene.camera.position, scene.camera.target, glm::vec3(0, 1, 0));
    const glm::mat4 proj =
        glm::perspective(glm::radians(scene.camera.fovYDeg), float(size.x) / float(size.y), 0.1f, 100.0f);
    const glm::vec4 clip = proj * view * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int((ndc.x * 0.5f + 0.5f) * float(size.x)), int((0.5f - ndc.y * 0.5f) * float(size.y))};
}

RgbImage readImage(const render::RenderTarget& target) {
    const auto rgba = render::readPixels(target);
    RgbImage image;
    image.width = target.width;
    image.height = target.height;
    image.rgb.resize(std::size_t(target.width) * std::size_t(target.height) * 3);
    for (std::size_t i = 0, n = std::size_t(target.width) * std::size_t(target.height); i < n; ++i)
        for (std::size_t c = 0; c < 3; ++c) image.rgb[3 * i + c] = rgba[4 * i + c];
    return image;
}

RgbImage renderFrame(render::Renderer& renderer, const Scene& scene, const FrameRequest& r) {
    renderer.setCubeSize(r.cubeSize);
    render::OffscreenTarget target(r.size.x, r.size.y);
    const render::FrameContext frame{scene, r.timeS, sceneCamera(scene), r.size, r.view, r.reflections, r.drawBall};
    render::Supersampler(r.samples).render(renderer, frame, target.target());
    return readImage(target.target());
}

RgbImage renderFrame(const Scene& scene, const FrameRequest& request) {
    render::Renderer renderer({request.cubeSize}, flatNormalMap(64, 32));
    return renderFrame(renderer, scene, request);
}

} // namespace dimple::test
