// `dimple render --shoot-at` as a person runs it: a shot that reaches the
// ball by --time dents the saved map, one that misses or has not arrived
// leaves it byte for byte as it was, and bad projectile flags are one-line
// errors that write nothing.

#include "cli/cli_fixture.h"
#include "support/temp_dir.h"

namespace dimple::test {
namespace {

// The map `render` saves with the given extra arguments.
std::vector<std::uint8_t> savedMap(const TempDir& dir, const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render",
                                     "--out",
                                     dir.file(name + ".png"),
                                     "--size",
                                     "64x36",
                                     "--save-normal-map",
                                     dir.file(name + "-map.png")};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = runDimple(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return readFileBytes(dir.file(name + "-map.png"));
}

TEST(Shoot, AHitDentsTheMapAndAMissOrALateShotDoesNot) {
    TempDir dir;
    const auto untouched = savedMap(dir, "none", {});
    ASSERT_FALSE(untouched.empty());
    // The demo camera is at 0,1.6,6: the ball's front is 5 m away, 0.25 s at 20 m/s.
    EXPECT_NE(savedMap(dir, "hit", {"--shoot-at", "0,1.2,0", "--time", "1"}), untouched);
    EXPECT_EQ(savedMap(dir, "miss", {"--shoot-at", "1.6,1.3,0", "--time", "1"}), untouched);
    EXPECT_EQ(savedMap(dir, "early", {"--shoot-at", "0,1.2,0", "--time", "0.1"}), untouched);
    EXPECT_EQ(savedMap(dir, "floor", {"--shoot-at", "0,0,3", "--time", "1"}), untouched);
    EXPECT_NE(savedMap(dir, "fast", {"--shoot-at", "0,1,0", "--projectile-speed", "3000", "--time", "0.01"}),
              untouched);
}

struct BadFlag {
    const char* name;
    std::vector<std::string> args;
    const char* mentions;
};

class ShootBadInput : public ::testing::TestWithParam<BadFlag> {};

TEST_P(ShootBadInput, FailsWithOneLineAndWritesNothing) {
    TempDir dir;
    std::vector<std::string> args = {"render", "--out", dir.file("x.png")};
    args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
    const ProcessResult r = runDimple(args);
    expectUsageError(r);
    EXPECT_NE(r.err.find(GetParam().mentions), std::string::npos) << r.err;
    EXPECT_TRUE(dir.entries().empty());
}

INSTANTIATE_TEST_SUITE_P(Cli, ShootBadInput,
                         ::testing::Values(BadFlag{"GravityNegative", {"--gravity", "-1"}, "--gravity"},
                                           BadFlag{"GravityNotFinite", {"--gravity", "inf"}, "inf"},
                                           BadFlag{"SpeedZero", {"--projectile-speed", "0"}, "--projectile-speed"},
                                           BadFlag{"SpeedWords", {"--projectile-speed", "fast"}, "fast"},
                                           BadFlag{"ShootAtTwoNumbers", {"--shoot-at", "1,2"}, "1,2"},
                                           BadFlag{"ShootAtTheCamera", {"--shoot-at", "0,1.6,6"}, "camera"}),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace dimple::test
