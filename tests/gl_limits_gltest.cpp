// Sizes the GL cannot take are refused before any work, with the reason.

#include "gl/gl_fixture.h"
#include "gl/limits.h"

namespace dimple::test {
namespace {

class GlLimitsTest : public GlTest {};

TEST_F(GlLimitsTest, ACubeLargerThanTheGlAllowsIsRefused) {
    gl::Limits limits = gl::queryLimits();
    limits.maxCubeMapSize = 64;
    const Status refused = gl::checkCubeSize(128, limits);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("--cube-size 128"), std::string::npos) << refused.error().message;
    EXPECT_TRUE(gl::checkCubeSize(64, limits));
}

TEST_F(GlLimitsTest, ASmallCubeIsAcceptedAndARefusalSaysWhy) {
    const gl::Limits limits = gl::queryLimits();
    // 48 MiB of RGBA16F: any GL 4.5 can make that.
    EXPECT_TRUE(gl::checkCubeSize(1024, limits));
    // 3 GiB: llvmpipe cannot (no texture over 1 GiB); a large GPU may, and
    // then there is no refusal to read.
    if (const Status big = gl::checkCubeSize(8192, limits); !big) {
        EXPECT_NE(big.error().message.find("--cube-size 8192"), std::string::npos) << big.error().message;
        EXPECT_NE(big.error().message.find("GiB"), std::string::npos) << big.error().message;
    }
}

} // namespace
} // namespace dimple::test
