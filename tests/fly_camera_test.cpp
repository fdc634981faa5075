// The fly camera's view as flags: what it prints reads back as its own
// position and target to the last bit, and a camera built from those flags
// looks the same way.

#include "app/fly_camera.h"

#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

namespace dimple::app {
namespace {

// The three numbers after `name`, read as the command line reads them.
glm::vec3 readBack(const std::string& flags, const std::string& name) {
    std::istringstream in(flags);
    std::string word, value;
    while (in >> word && word != name) {
    }
    in >> value;
    glm::vec3 v{0.0f};
    const char* at = value.data();
    const char* end = value.data() + value.size();
    for (int i = 0; i < 3; ++i) {
        const auto [next, ec] = std::from_chars(at, end, v[i]);
        EXPECT_EQ(ec, std::errc()) << value;
        at = next + (i < 2);
    }
    EXPECT_EQ(at, end) << value;
    return v;
}

TEST(FlyCamera, PrintedFlagsReadBackAsItsPositionAndTarget) {
    FlyCamera camera({{0.3f, 1.6f, 6.0f}, glm::vec3(0.0f, 1.0f, 0.0f) - glm::vec3(0.3f, 1.6f, 6.0f), 60.0f});
    // Numbers with long decimals, and tiny and large ones.
    camera.turn(123.4f, -37.9f);
    camera.move({{0.7f, -0.3f, 1.0f}, true}, 0.337f);
    for (float far : {1e-7f, 12345.678f}) {
        camera.move({{far, 0.0f, 0.0f}, false}, 1.0f / 3.0f);
        const std::string flags = cameraFlags(camera);
        EXPECT_EQ(readBack(flags, "--camera-position"), camera.pose().position) << flags;
        EXPECT_EQ(readBack(flags, "--camera-target"), camera.target()) << flags;
    }
}

TEST(FlyCamera, TheTargetIsAheadAsFarAsTheStartsAndRebuildsTheSameView) {
    const glm::vec3 position{0.5f, 1.4f, 5.0f}, target{0.0f, 1.1f, 0.0f};
    FlyCamera camera({position, target - position, 60.0f});
    EXPECT_LT(glm::distance(camera.target(), target), 1e-5f) << "unmoved, it is the start's target";
    camera.turn(80.0f, 25.0f);
    camera.move({{0.0f, 0.0f, 1.0f}, false}, 0.4f);
    const render::CameraPose moved = camera.pose();
    EXPECT_NEAR(glm::distance(moved.position, camera.target()), glm::distance(position, target), 1e-5f);
    // As the window does with --camera-position and --camera-target.
    const FlyCamera again({moved.position, camera.target() - moved.position, 60.0f});
    EXPECT_LT(glm::distance(again.pose().forward, moved.forward), 1e-6f);
}

} // namespace
} // namespace dimple::app
