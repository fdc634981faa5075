// A crater pressed into the normal map, read back texel by texel: a bowl
// whose normals lean toward its centre inside a rim that leans out, heights
// that follow the profile, nothing touched outside it, and two craters that
// compose like dents in metal rather than one replacing the other.

#include "gl/gl_fixture.h"
#include "render/crater_stamp.h"
#include "sim/crater_profile.h"
#include "sim/picking.h"
#include "support/named_direction.h"
#include "support/sphere_map.h"

#include <glm/gtc/matrix_transform.hpp>

namespace dimple::test {
namespace {

constexpr int kWidth = 512, kHeight = 256;

struct Stamped {
    NormalMapImage before, after;
};

Crater craterToward(const render::Renderer& renderer, glm::vec3 direction, float radius, float depth) {
    const auto hit = pickFromCentre(renderer.mirrorBvh(0), direction, glm::mat4(1.0f));
    EXPECT_TRUE(hit);
    return craterAt(*hit, radius, depth, 1.0f);
}

// Presses `craters` in order into `start` on the renderer's own mesh.
NormalMapImage press(const NormalMapImage& start, const std::vector<glm::vec3>& directions, float radius = 0.3f,
                     float depth = 0.05f) {
    render::Renderer renderer({64}, start);
    render::CraterStamp stamp(renderer.mirrorBvh(0));
    for (glm::vec3 d : directions) stamp.press(renderer.normalMap(0), craterToward(renderer, d, radius, depth));
    return renderer.normalMap(0).download();
}

// The map as the GPU holds it (half floats), for bit comparisons.
NormalMapImage uploaded(const NormalMapImage& image) {
    render::NormalMap map(image);
    return map.download();
}

float distanceTo(glm::vec3 direction, int x, int y) {
    return glm::distance(sphereTexel(x, y, kWidth, kHeight).position, glm::normalize(direction));
}

class CraterStampTest : public GlTest {};

TEST_F(CraterStampTest, BowlLeansTowardTheCentreAndTheRimLeansOut) {
    const glm::vec3 where{0.2f, 0.1f, 1.0f};
    const glm::vec3 centre = glm::normalize(where);
    const NormalMapImage map = press(flatNormalMap(kWidth, kHeight), {where});
    int bowl = 0, rim = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const float d = distanceTo(where, x, y);
            if (d > 0.3f) continue;
            const SphereTexel t = sphereTexel(x, y, kWidth, kHeight);
            const glm::vec3 n = objectNormal(map, x, y);
            const glm::vec3 lean = n - t.position * glm::dot(n, t.position);
            const glm::vec3 inward = glm::normalize(centre - t.position * glm::dot(centre, t.position));
            // Where the profile's slope is clearly non-zero (it crosses zero at 0.632 r).
            if (d > 0.03f && d < 0.17f) {
                EXPECT_GT(glm::dot(lean, inward), 0.0f) << x << "," << y;
                ++bowl;
            } else if (d > 0.21f && d < 0.28f) {
                EXPECT_LT(glm::dot(lean, inward), 0.0f) << x << "," << y;
                ++rim;
            }
            // The lean's size is the slope's: tan(tilt) = |dh/dd|. The
            // sampled polygon, chord distance and half floats agree with
            // the analytic sphere to a couple of percent of the steepest slope.
            const float tilt = glm::length(lean) / glm::dot(n, t.position);
            EXPECT_NEAR(tilt, std::abs(craterSlope(d, 0.3f, 0.05f)), 0.02f) << x << "," << y;
        }
    }
    EXPECT_GT(bowl, 100);
    EXPECT_GT(rim, 100);
}

TEST_F(CraterStampTest, HeightFollowsTheProfile) {
    const glm::vec3 where{0.0f, -0.4f, 1.0f};
    const NormalMapImage start = paintedMap(kWidth, kHeight);
    const NormalMapImage before = uploaded(start), after = press(start, {where});
    float deepest = 0.0f;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t i = std::size_t(y) * kWidth + x;
            const float added = after.texels[i].w - before.texels[i].w;
            // Half floats near 0.05 keep about 3e-5; the rest is the polygon.
            EXPECT_NEAR(added, craterHeight(distanceTo(where, x, y), 0.3f, 0.05f), 1e-3f) << x << "," << y;
            deepest = std::min(deepest, added);
        }
    }
    EXPECT_NEAR(deepest, -0.05f, 1e-3f);
}

class CraterFootprintTest : public GlTest, public ::testing::WithParamInterface<NamedDirection> {};

TEST_P(CraterFootprintTest, TexelsOutsideItAreBitIdentical) {
    const glm::vec3 where = GetParam().direction;
    const NormalMapImage start = paintedMap(kWidth, kHeight);
    const NormalMapImage before = uploaded(start), after = press(start, {where});
    int changed = 0;
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t i = std::size_t(y) * kWidth + x;
            const bool same = sameBits(before.texels[i], after.texels[i]);
            changed += !same;
            // Two percent of the radius: the polygon and the padding's
            // extrapolated positions stand that far off the sphere at most.
            if (distanceTo(where, x, y) > 1.02f * 0.3f) {
                ASSERT_TRUE(same) << "texel " << x << "," << y;
            }
        }
    }
    EXPECT_GT(changed, 1000);
}

INSTANTIATE_TEST_SUITE_P(Places, CraterFootprintTest,
                         ::testing::Values(NamedDirection{"equator", {0.3f, 0.1f, 1.0f}},
                                           NamedDirection{"seam", {0.05f, 0.2f, -1.0f}},
                                           NamedDirection{"north_pole", {0.0f, 1.0f, 0.0f}},
                                           NamedDirection{"near_south_pole", {0.1f, -1.0f, -0.1f}}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(CraterStampTest, OverlappingCratersCompose) {
    // B sits 0.1 east of A. West of A both bowls lean east, toward their
    // centres: dents in metal lean further there than either alone. A plain
    // overwrite would show B's lean, a blend something in between.
    const glm::vec3 a{0.0f, 0.0f, 1.0f}, b{0.1f, 0.0f, 1.0f};
    const NormalMapImage flat = flatNormalMap(kWidth, kHeight);
    const NormalMapImage onlyA = press(flat, {a}), onlyB = press(flat, {b}), both = press(flat, {a, b});
    const NormalMapImage before = uploaded(flat);

    // West of A by 0.06: in both bowls, where both slopes are steep.
    const int x = int(std::lround((0.5f - 0.06f / glm::two_pi<float>()) * kWidth - 0.5f)), y = kHeight / 2;
    const std::size_t i = std::size_t(y) * kWidth + x;
    // The angle the normal leans toward +u (east), in degrees.
    const auto lean = [&](const NormalMapImage& m) { return glm::degrees(std::atan2(m.texels[i].x, m.texels[i].z)); };
    EXPECT_GT(lean(onlyA), 5.0f);
    EXPECT_GT(lean(onlyB), 5.0f);
    // Reoriented normal mapping turns B's normal by A's tilt, so in the plane
    // both lean in the angles add. Half a degree: half floats and the polygon.
    EXPECT_NEAR(lean(both), lean(onlyA) + lean(onlyB), 0.5f);

    int overlap = 0;
    float sumFromOverwrite = 0.0f;
    for (std::size_t k = 0; k < flat.texels.size(); ++k) {
        const glm::vec4 overwrite = sameBits(onlyB.texels[k], before.texels[k]) ? onlyA.texels[k] : onlyB.texels[k];
        const bool inA = !sameBits(onlyA.texels[k], before.texels[k]);
        const bool inB = !sameBits(onlyB.texels[k], before.texels[k]);
        // Heights add: half floats keep 1e-4 of a 0.05-deep crater.
        ASSERT_NEAR(both.texels[k].w, onlyA.texels[k].w + onlyB.texels[k].w, 1e-4f) << k;
        if (!(inA && inB)) continue;
        ++overlap;
        sumFromOverwrite += glm::distance(glm::vec3(both.texels[k]), glm::vec3(overwrite));
    }
    ASSERT_GT(overlap, 1000);
    // A mean difference of 0.03 is about 2 degrees of tilt: plainly visible
    // in a mirror, far beyond half-float rounding.
    EXPECT_GT(sumFromOverwrite / float(overlap), 0.03f);
}

TEST_F(CraterStampTest, ACraterThatMissesTheMeshChangesNothing) {
    render::Renderer renderer({64}, paintedMap(kWidth, kHeight));
    const NormalMapImage before = renderer.normalMap(0).download();
    render::CraterStamp stamp(renderer.mirrorBvh(0));
    const render::TexelPatch patch = stamp.press(renderer.normalMap(0), {{0, 0, 3}, {0, 0, 1}, 0.2f, 0.05f});
    EXPECT_TRUE(patch.rects().empty());
    const NormalMapImage after = renderer.normalMap(0).download();
    EXPECT_EQ(std::memcmp(before.texels.data(), after.texels.data(), before.texels.size() * sizeof(glm::vec4)), 0);
}

TEST_F(CraterStampTest, ReleasesEveryGlObject) {
    const int live = gl::liveObjectCount();
    {
        render::Renderer renderer({64}, flatNormalMap(kWidth, kHeight));
        render::CraterStamp stamp(renderer.mirrorBvh(0));
        stamp.press(renderer.normalMap(0), craterToward(renderer, {0, 0, -1}, 0.2f, 0.05f));
    }
    EXPECT_EQ(gl::liveObjectCount(), live);
}

} // namespace
} // namespace dimple::test
