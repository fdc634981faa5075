// Ballistics a person could check with a pencil: a shot lands where its
// trajectory meets the ball, fast shots do not tunnel, the frame rate changes
// nothing, and shots stop on what they hit.

#include "scene/mesh.h"
#include "sim/collide.h"
#include "sim/projectiles.h"
#include "support/fine_sphere.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace dimple {
namespace {

// A close sphere stands in for the mirror: these tests are about the simulation.
const MeshBvh& mirrorBvh() { return test::fineSphereBvh(); }

// A flat face of this mesh lies inside the unit sphere by at most about
// 1 - cos(pi / 128)^2 = 6e-4 at its middle; the hit point is on the face.
constexpr float kChordalError = 1e-3f;

glm::mat4 ballModel(const MirrorDesc& ball) {
    return glm::scale(glm::translate(glm::mat4(1.0f), ball.center), glm::vec3(ball.radius));
}

Scene emptyScene(glm::vec3 center = {0, 1, 0}, float radius = 1.0f) {
    Scene scene;
    scene.objects.clear();
    scene.mirrors[0].center = center;
    scene.mirrors[0].radius = radius;
    return scene;
}

ProjectileSettings settings(float speed, float gravity) {
    ProjectileSettings s;
    s.speed = speed;
    s.gravity = gravity;
    return s;
}

std::vector<Impact> run(Projectiles& sim, const Scene& scene, double untilS, double frameS) {
    std::vector<Impact> impacts;
    const MirrorBody mirror[] = {{mirrorBvh(), ballModel(scene.mirrors[0])}};
    for (double t = 0.0; t < untilS + 0.5 * frameS; t += frameS) sim.advanceTo(t, scene, mirror, impacts);
    return impacts;
}

std::vector<Impact> shoot(const Scene& scene, const ProjectileSettings& s, glm::vec3 from, glm::vec3 at,
                          double untilS = 2.0) {
    Projectiles sim(s);
    sim.fire({from, at - from}, 0.0);
    return run(sim, scene, untilS, 1.0 / 60.0);
}

struct AimCase {
    const char* name;
    glm::vec3 from;
    glm::vec3 direction; // from the ball's centre to the aimed surface point
};

class StraightShot : public ::testing::TestWithParam<AimCase> {};

TEST_P(StraightShot, WithoutGravityHitsTheAimedPoint) {
    const AimCase& c = GetParam();
    const Scene scene = emptyScene({0.5f, 1.0f, -0.5f}, 0.8f);
    const glm::vec3 unit = glm::normalize(c.direction);
    const glm::vec3 target = scene.mirrors[0].center + scene.mirrors[0].radius * unit;
    const auto impacts = shoot(scene, settings(20.0f, 0.0f), c.from, target);
    ASSERT_EQ(impacts.size(), 1u);
    const Impact& hit = impacts[0];
    // The faces lie inside the sphere by up to the chordal error; along the
    // shot's line that gap stretches by 1 / cos(incidence).
    const float tolerance = kChordalError / -glm::dot(glm::normalize(target - c.from), unit);
    EXPECT_LT(glm::distance(hit.objectPoint, unit), tolerance);
    EXPECT_LT(glm::distance(hit.worldPoint, target), tolerance * scene.mirrors[0].radius);
    EXPECT_GT(glm::dot(hit.objectNormal, unit), 0.999f);
    EXPECT_NEAR(glm::length(hit.velocity), 20.0f, 1e-3f);
    EXPECT_NEAR(hit.metresPerUnit, scene.mirrors[0].radius, 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(Aims, StraightShot,
                         ::testing::Values(AimCase{"head_on", {0.5f, 1.0f, 6.0f}, {0, 0, 1}},
                                           AimCase{"north_pole", {0.5f, 8.0f, -0.5f}, {0, 1, 0}},
                                           AimCase{"seam_from_behind", {0.5f, 1.5f, -7.0f}, {0, 0.1f, -1}},
                                           AimCase{"oblique", {4.0f, 2.5f, 5.0f}, {0.6f, 0.3f, 0.5f}},
                                           AimCase{"grazing", {-6.0f, 1.0f, 0.5f}, {-0.2f, 0, 1}}),
                         [](const auto& info) { return std::string(info.param.name); });

// Bisection on |p(t) - c| = r along the closed-form trajectory, in double.
double analyticArrival(glm::dvec3 o, glm::dvec3 v, double g, glm::dvec3 c, double r) {
    auto outside = [&](double t) {
        const glm::dvec3 p = o + t * v - glm::dvec3(0, 0.5 * g * t * t, 0);
        return glm::length(p - c) > r;
    };
    double lo = 0.0, hi = 0.0;
    while (outside(hi)) lo = hi, hi += 1e-3; // the first millisecond inside
    for (int i = 0; i < 60; ++i) (outside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    return lo;
}

TEST(Ballistics, WithGravityLandsWhereTheArcMeetsTheSphere) {
    const Scene scene = emptyScene({0.3f, 1.2f, -0.4f}, 0.9f);
    const glm::vec3 from{1.0f, 1.5f, 6.0f};
    for (float speed : {12.0f, 20.0f, 40.0f}) {
        const ProjectileSettings s = settings(speed, 9.81f);
        // Aimed above the centre by the drop a flat shot would have, so it lands on the front.
        const float flightS = glm::distance(from, scene.mirrors[0].center) / speed;
        const glm::vec3 aim = scene.mirrors[0].center + glm::vec3(0, 0.5f * 9.81f * flightS * flightS, 0);
        const auto impacts = shoot(scene, s, from, aim);
        ASSERT_EQ(impacts.size(), 1u) << speed;
        const glm::dvec3 v = glm::dvec3(speed * glm::normalize(aim - from));
        const double t =
            analyticArrival(glm::dvec3(from), v, 9.81, glm::dvec3(scene.mirrors[0].center), scene.mirrors[0].radius);
        const glm::vec3 expected = glm::vec3(glm::dvec3(from) + t * v - glm::dvec3(0, 0.5 * 9.81 * t * t, 0));
        // The mesh's chordal error in metres, stretched along the path by
        // 1 / cos(incidence), plus the chord between two steps departing from
        // the arc by g dt^2 / 8 = 2e-5 m.
        const glm::vec3 normal = glm::normalize(expected - scene.mirrors[0].center);
        const float cosIncidence = -glm::dot(glm::normalize(impacts[0].velocity), normal);
        const float tolerance = kChordalError * scene.mirrors[0].radius / cosIncidence + 2e-5f;
        EXPECT_LT(glm::distance(impacts[0].worldPoint, expected), tolerance) << speed;
        EXPECT_NEAR(impacts[0].timeS, t, tolerance / speed) << speed;
        // The velocity at the arrival time found: the time is off by at most
        // tolerance / speed (above), and gravity turns that into g times as
        // many m/s; float rounding of a 40 m/s velocity adds 1e-5.
        const float velocityTolerance = 9.81f * tolerance / speed + 1e-4f;
        EXPECT_LT(glm::distance(impacts[0].velocity, glm::vec3(v) - glm::vec3(0, 9.81 * t, 0)), velocityTolerance)
            << speed;
    }
}

TEST(Ballistics, AMissMakesNoImpact) {
    const Scene scene = emptyScene();
    const auto impacts = shoot(scene, settings(20.0f, 0.0f), {0, 1, 6}, {1.02f, 1.0f, 0.0f});
    EXPECT_TRUE(impacts.empty());
}

TEST(Ballistics, AShotAt3000MetresASecondStillHits) {
    const Scene scene = emptyScene();
    // 12.5 m a step: the ball's 2 m are crossed inside one step.
    const auto impacts = shoot(scene, settings(3000.0f, 9.81f), {0, 1, 30}, {0, 1, 0});
    ASSERT_EQ(impacts.size(), 1u);
    // Over 30 m at 3 km/s the drop is 0.5 g (0.01 s)^2 = 0.5 mm.
    EXPECT_LT(glm::distance(impacts[0].worldPoint, glm::vec3(0, 1, 1)), kChordalError + 1e-3f);
}

// Shots fired at chosen times, some at the ball, some past it.
void fireVolley(Projectiles& sim) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> spread(-1.3f, 1.3f);
    for (int i = 0; i < 40; ++i)
        sim.fire({{0.0f, 1.6f, 6.0f}, glm::vec3(spread(rng), 1.0f + spread(rng), 0.0f) - glm::vec3(0, 1.6f, 6)},
                 0.0137 * i);
}

// --shoot-at in the window and in `render`: one volley, so one answer to a
// target at the muzzle.
TEST(Volley, ATargetAtTheMuzzleFiresNothingAndSaysWhich) {
    const Scene scene = emptyScene();
    const glm::vec3 muzzle{0.0f, 1.6f, 6.0f};
    const std::vector<glm::vec3> targets = {{0, 1, 0}, muzzle, {1, 1, 0}};
    Projectiles refused(settings(20.0f, 0.0f));
    const Status status = fireVolley(refused, muzzle, targets, 0.0);
    ASSERT_FALSE(status);
    EXPECT_NE(status.error().message.find("0,1.6,6 is the camera's position"), std::string::npos)
        << status.error().message;
    EXPECT_TRUE(run(refused, scene, 0.0, 1.0 / 60.0).empty());
    EXPECT_EQ(refused.liveCount(), 0u) << "not even the targets before it";

    Projectiles fired(settings(20.0f, 0.0f));
    ASSERT_TRUE(fireVolley(fired, muzzle, {{targets[0], targets[2]}}, 0.0));
    run(fired, scene, 0.0, 1.0 / 60.0);
    EXPECT_EQ(fired.liveCount(), 2u);
}

TEST(Impacts, NameTheMirrorTheyStruck) {
    const Scene scene = emptyScene();
    const auto impacts = shoot(scene, settings(20.0f, 0.0f), {0, 1, 6}, {0, 1, 0});
    ASSERT_EQ(impacts.size(), 1u);
    EXPECT_EQ(impacts[0].mirror, 0u);
}

TEST(Determinism, FrameRateChangesNothingBitForBit) {
    const Scene scene = emptyScene();
    std::vector<Impact> byRate[2];
    const double frames[2] = {1.0 / 30.0, 1.0 / 300.0};
    for (int r = 0; r < 2; ++r) {
        Projectiles sim(settings(20.0f, 9.81f));
        fireVolley(sim);
        byRate[r] = run(sim, scene, 3.0, frames[r]);
    }
    ASSERT_GT(byRate[0].size(), 10u);
    ASSERT_EQ(byRate[0].size(), byRate[1].size());
    for (std::size_t i = 0; i < byRate[0].size(); ++i) {
        EXPECT_EQ(std::memcmp(&byRate[0][i], &byRate[1][i], sizeof(Impact)), 0) << i;
        const Crater a = craterFromImpact(byRate[0][i], {}), b = craterFromImpact(byRate[1][i], {});
        EXPECT_EQ(std::memcmp(&a, &b, sizeof(Crater)), 0) << i;
    }
}

TEST(Crowd, AThousandProjectilesFlyAndLandOrExpire) {
    const Scene scene = emptyScene();
    ProjectileSettings s = settings(20.0f, 9.81f);
    s.maxLive = 1000;
    Projectiles sim(s);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> spread(-4.0f, 4.0f);
    for (int i = 0; i < 1000; ++i)
        sim.fire({{0.0f, 1.6f, 6.0f}, glm::vec3(spread(rng), 2.0f + spread(rng), -10.0f)}, 0.0);
    const MirrorBody mirror[] = {{mirrorBvh(), ballModel(scene.mirrors[0])}};
    std::vector<Impact> impacts;
    sim.advanceTo(0.0, scene, mirror, impacts);
    EXPECT_EQ(sim.liveCount(), 1000u);
    for (double t = 0.0; t <= s.lifetimeS + 0.1; t += 1.0 / 60.0) {
        sim.advanceTo(t, scene, mirror, impacts);
        std::vector<Object> drawn;
        sim.appendObjects(scene, t, drawn);
        ASSERT_EQ(drawn.size(), sim.liveCount());
        for (const Object& o : drawn) ASSERT_TRUE(std::isfinite(glm::dot(o.center, o.center)));
        if (t < s.lifetimeS - kProjectileStepS) {
            ASSERT_EQ(sim.liveCount() + impacts.size(), 1000u) << "only the mirror removes before the lifetime";
        }
    }
    EXPECT_GT(impacts.size(), 0u);
    for (const Impact& i : impacts) EXPECT_LT(std::abs(glm::length(i.objectPoint) - 1.0f), kChordalError);
    EXPECT_EQ(sim.liveCount(), 0u) << "all expired";
}

TEST(Crowd, TheOldestGoesWhenTooManyLive) {
    const Scene scene = emptyScene();
    ProjectileSettings s = settings(20.0f, 0.0f);
    s.maxLive = 100;
    Projectiles sim(s);
    for (int i = 0; i < 20; ++i) sim.fire({{0, 1, 6}, {0, 0, -1}}, 0.0); // would hit the ball
    for (int i = 0; i < 100; ++i) sim.fire({{0, 1, 6}, {0, 0, 1}}, 0.0); // away from it
    EXPECT_TRUE(run(sim, scene, 1.0, 1.0 / 60.0).empty());
    EXPECT_EQ(sim.liveCount(), 100u);
}

// The capture tracks a projectile by its serial: when the oldest goes, the
// others keep theirs, so the ones that did not move are not drawn again.
TEST(Crowd, SerialsStayWithTheirProjectilesWhenTheOldestGoes) {
    const Scene scene = emptyScene();
    ProjectileSettings s = settings(20.0f, 0.0f);
    s.maxLive = 3;
    Projectiles sim(s);
    for (int i = 0; i < 3; ++i) sim.fire({{float(i), 1, 6}, {0, 0, 1}}, 0.0);
    run(sim, scene, 0.1, 1.0 / 60.0);
    std::vector<Object> drawn;
    std::vector<std::uint64_t> serials;
    sim.appendObjects(scene, 0.1, drawn, &serials);
    EXPECT_EQ(serials, (std::vector<std::uint64_t>{0, 1, 2}));
    sim.fire({{5, 1, 6}, {0, 0, 1}}, 0.1);
    run(sim, scene, 0.2, 1.0 / 60.0);
    drawn.clear();
    serials.clear();
    sim.appendObjects(scene, 0.2, drawn, &serials);
    ASSERT_EQ(serials, (std::vector<std::uint64_t>{1, 2, 3})) << "the first shot made room for the fourth";
    EXPECT_EQ(drawn[0].center.x, 1.0f) << "serial 1 is still the second shot";
}

struct StopCase {
    const char* name;
    Object object;
    glm::vec3 aim;
    glm::vec3 rest; // the projectile's centre, one radius off the surface
};

Object shape(Shape kind, glm::vec3 center, glm::vec3 size, float radius) {
    Object o;
    o.shape = kind;
    o.center = center;
    o.size = size;
    o.radius = radius;
    return o;
}

class Stops : public ::testing::TestWithParam<StopCase> {};

TEST_P(Stops, OnWhatItHitsAndStaysUntilItExpires) {
    const StopCase& c = GetParam();
    Scene scene = emptyScene({0, 1, -20}); // the ball well out of the way
    scene.objects.push_back(c.object);
    Projectiles sim(settings(20.0f, 0.0f));
    sim.fire({{0.0f, 1.6f, 6.0f}, c.aim - glm::vec3(0.0f, 1.6f, 6.0f)}, 0.0);
    EXPECT_TRUE(run(sim, scene, 2.0, 1.0 / 60.0).empty());
    std::vector<Object> drawn;
    sim.appendObjects(scene, 2.0, drawn);
    ASSERT_EQ(drawn.size(), 1u);
    EXPECT_EQ(sim.flyingCount(), 0u);
    EXPECT_LT(glm::distance(drawn[0].center, c.rest), 1e-4f);
    run(sim, scene, sim.settings().lifetimeS + 0.1, 1.0 / 60.0);
    EXPECT_EQ(sim.liveCount(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, Stops,
    ::testing::Values(StopCase{"floor", shape(Shape::Plane, {0, 0, 0}, {24, 0, 24}, 0), {0, 0, 3}, {0, 0.05f, 3}},
                      StopCase{"box", shape(Shape::Box, {0, 1.6f, 0}, {1, 1, 1}, 0), {0, 1.6f, 0}, {0, 1.6f, 0.55f}},
                      StopCase{"sphere", shape(Shape::Sphere, {0, 1.6f, 0}, {}, 0.5f), {0, 1.6f, 0}, {0, 1.6f, 0.55f}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Stops, ARestingProjectileRidesItsOrbitingObject) {
    Scene scene = emptyScene({0, 1, -20});
    Object box = shape(Shape::Box, {0, 1.6f, 0}, {1, 1, 1}, 0);
    box.orbit = Orbit{{0, 1.6f, -3}, {0, 1, 0}, 100.0f};
    scene.objects.push_back(box);
    Projectiles sim(settings(40.0f, 0.0f));
    sim.fire({{0.0f, 1.6f, 6.0f}, {0, 0, -1}}, 0.0);
    run(sim, scene, 3.0, 1.0 / 60.0);
    std::vector<Object> drawn;
    sim.appendObjects(scene, 3.0, drawn);
    ASSERT_EQ(drawn.size(), 1u);
    const glm::vec3 centre = objectCenterAt(box, 3.0);
    // On the box's surface (half extent 0.5, plus the projectile's 0.05).
    const glm::vec3 gap = glm::abs(drawn[0].center - centre);
    EXPECT_NEAR(std::max({gap.x, gap.y, gap.z}), 0.55f, 1e-3f);
}

TEST(Collide, SegmentsAgainstShapes) {
    const auto box = segmentHitsBox({-3, 0.2f, 0}, {3, 0.2f, 0}, {0, 0, 0}, {2, 2, 2});
    ASSERT_TRUE(box);
    EXPECT_FLOAT_EQ(box->t, 2.0f / 6.0f);
    EXPECT_EQ(box->normal, glm::vec3(-1, 0, 0));
    EXPECT_FALSE(segmentHitsBox({-3, 1.2f, 0}, {3, 1.2f, 0}, {0, 0, 0}, {2, 2, 2}));
    EXPECT_FALSE(segmentHitsBox({-3, 0, 0}, {-1.5f, 0, 0}, {0, 0, 0}, {2, 2, 2})) << "stops short";
    const auto inside = segmentHitsBox({0.9f, 0, 0}, {0.9f, 0, 5}, {0, 0, 0}, {2, 2, 2});
    ASSERT_TRUE(inside);
    EXPECT_EQ(inside->t, 0.0f);
    EXPECT_EQ(inside->normal, glm::vec3(1, 0, 0)) << "out through the nearest face";

    const auto sphere = segmentHitsSphere({0, 0, 5}, {0, 0, -5}, {0, 0, 0}, 1.0f);
    ASSERT_TRUE(sphere);
    EXPECT_FLOAT_EQ(sphere->t, 0.4f);
    EXPECT_EQ(sphere->normal, glm::vec3(0, 0, 1));
    EXPECT_FALSE(segmentHitsSphere({0, 0, 5}, {0, 0, 10}, {0, 0, 0}, 1.0f)) << "moving away";

    const auto floor = segmentHitsRectangle({1, 2, 1}, {1, -2, 1}, {0, 0, 0}, {4, 4});
    ASSERT_TRUE(floor);
    EXPECT_FLOAT_EQ(floor->t, 0.5f);
    EXPECT_EQ(floor->normal, glm::vec3(0, 1, 0));
    EXPECT_FALSE(segmentHitsRectangle({3, 2, 1}, {3, -2, 1}, {0, 0, 0}, {4, 4})) << "past the edge";
    EXPECT_TRUE(segmentNearSphere({-5, 0.9f, 0}, {5, 0.9f, 0}, {0, 0, 0}, 1.0f));
    EXPECT_FALSE(segmentNearSphere({-5, 1.1f, 0}, {5, 1.1f, 0}, {0, 0, 0}, 1.0f));
}

Impact impactAt(float speed, float incidenceDeg) {
    const float a = glm::radians(incidenceDeg);
    Impact i{};
    i.objectPoint = {0, 0, 1};
    i.objectNormal = {0, 0, 1};
    i.objectDirection = {std::sin(a), 0.0f, -std::cos(a)};
    i.velocity = speed * i.objectDirection;
    i.metresPerUnit = 2.0f;
    return i;
}

TEST(CraterLaw, GrowsWithSpeedAndStretchesForGrazingHits) {
    const CraterLaw law;
    const Crater reference = craterFromImpact(impactAt(20.0f, 0.0f), law);
    EXPECT_FLOAT_EQ(reference.radius, law.radius / 2.0f) << "metres -> object units";
    EXPECT_FLOAT_EQ(reference.depth, law.depth / 2.0f);
    EXPECT_FLOAT_EQ(reference.stretch, 1.0f);
    EXPECT_EQ(reference.center, glm::vec3(0, 0, 1));

    const Crater fast = craterFromImpact(impactAt(160.0f, 0.0f), law);
    EXPECT_FLOAT_EQ(fast.radius, 2.0f * reference.radius) << "8x the speed, cube root: 2x the size";
    EXPECT_FLOAT_EQ(craterFromImpact(impactAt(3000.0f, 0.0f), law).radius, CraterLaw::kMaxScale * reference.radius);
    EXPECT_FLOAT_EQ(craterFromImpact(impactAt(0.01f, 0.0f), law).radius, CraterLaw::kMinScale * reference.radius);

    const Crater grazing = craterFromImpact(impactAt(20.0f, 60.0f), law);
    EXPECT_NEAR(grazing.stretch, 2.0f, 1e-5f);
    EXPECT_NEAR(grazing.depth, reference.depth * std::sqrt(0.5f), 1e-6f);
    EXPECT_LT(glm::distance(grazing.along, glm::vec3(1, 0, 0)), 1e-6f) << "along the track";
    EXPECT_FLOAT_EQ(craterFromImpact(impactAt(20.0f, 89.9f), law).stretch, CraterLaw::kMaxStretch);
    EXPECT_NEAR(glm::dot(reference.along, reference.normal), 0.0f, 1e-6f);
}

TEST(Trigger, FiresWhenPulledThenEightTimesASecond) {
    Trigger trigger(8.0);
    trigger.pull();
    int shots = 0;
    for (int frame = 0; frame < 100; ++frame) shots += trigger.fires(frame * 0.01);
    EXPECT_EQ(shots, 8);
    trigger.release();
    EXPECT_EQ(trigger.fires(1.0), 0);
    trigger.pull();
    EXPECT_EQ(trigger.fires(1.01), 1) << "a new pull fires at once";
    EXPECT_EQ(trigger.fires(1.02), 0);
}

// A click quicker than a frame: the button went down and up again before
// the frame read it.
TEST(Trigger, APullReleasedWithinTheFrameFiresOnce) {
    Trigger trigger(8.0);
    trigger.pull();
    trigger.release();
    EXPECT_EQ(trigger.fires(0.5), 1);
    EXPECT_EQ(trigger.fires(1.0), 0) << "released, so the rate does not go on";
}

TEST(Trigger, EveryPullWithinOneFrameFires) {
    Trigger trigger(8.0);
    trigger.pull();
    trigger.release();
    trigger.pull();
    EXPECT_EQ(trigger.fires(0.0), 2);
    EXPECT_EQ(trigger.fires(0.1), 0) << "held after the second pull: the rate's next shot is due at 0.125 s";
    EXPECT_EQ(trigger.fires(0.125), 1);
}

} // namespace
} // namespace dimple
