// Shutdown releases everything (sokol's shutdown_releases_all_objects): the
// wrappers count every GL object, so a renderer that has drawn frames at
// several sizes, cube resolutions and sample counts must leave the count
// where it found it.

#include "gl/gl_fixture.h"

#include "gl/object.h"
#include "scene/normal_map_file.h"

namespace dimple::test {
namespace {

using LeakTest = GlTest;

TEST_F(LeakTest, ARendererThatNeverDrewReleasesEveryGlObject) {
    const int live = gl::liveObjectCount();
    { render::Renderer renderer({64}, flatNormalMap(64, 32)); }
    EXPECT_EQ(gl::liveObjectCount(), live);
}

TEST_F(LeakTest, ARendererThatDrewAtSeveralSizesReleasesEveryGlObject) {
    const int live = gl::liveObjectCount();
    {
        render::Renderer renderer({0}, flatNormalMap(64, 32));
        const Scene scene = demoScene();
        // Each change of frame or cube size rebuilds targets: the old ones
        // must go as the new ones come.
        renderFrame(renderer, scene, {.size = {64, 36}, .cubeSize = 32});
        renderFrame(renderer, scene, {.size = {96, 54}, .cubeSize = 64});
        renderFrame(renderer, scene, {.size = {64, 36}, .cubeSize = 0});
        // Supersampled: its sample and sum targets, and a mipmapped cube
        // in place of the one-level one.
        renderFrame(renderer, scene, {.size = {96, 54}, .cubeSize = 0, .samples = 4});
        EXPECT_GT(gl::liveObjectCount(), live);
    }
    EXPECT_EQ(gl::liveObjectCount(), live);
}

TEST_F(LeakTest, RenderingAgainAtTheSameSizeCreatesNoGlObjects) {
    render::Renderer renderer({32}, flatNormalMap(64, 32));
    const Scene scene = demoScene();
    renderFrame(renderer, scene, {.size = {64, 36}, .cubeSize = 32});
    const int afterFirst = gl::liveObjectCount();
    for (int i = 0; i < 5; ++i) renderFrame(renderer, scene, {.size = {64, 36}, .timeS = 0.1 * i, .cubeSize = 32});
    EXPECT_EQ(gl::liveObjectCount(), afterFirst);
}

} // namespace
} // namespace dimple::test
