// Ray/mesh picking and the BVH: against the analytic sphere the mesh
// approximates, against a brute-force double-precision reference over every
// triangle, and on the traps: shared edges and vertices, grazing rays,
// origins inside, segments that stop short, the texture seam.

#include "scene/mesh.h"
#include "sim/mesh_bvh.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace dimple {
namespace {

constexpr int kSegments = 64;
constexpr int kRings = 32;

// How far inside the unit sphere the 64x32 polygon can dip. Every vertex lies
// on the sphere, so the deepest points are edge midpoints, and the longest
// edge is a quad's diagonal beside the equator, spanning dLon = 2 pi / S and
// dLat = pi / R at once: cos(theta) = cos(dLat) cos(dLon). Its midpoint sits
// at cos(theta / 2), so the depth is 1 - cos(theta / 2) = 0.0024 for 64x32.
// That is twice the 1 - cos(pi / S) = 0.0012 of a ring edge alone, which
// MeshBvhSphere.ChordalErrorBoundsTheMesh checks against the real mesh.
double chordalError(int segments, int rings) {
    const double dLon = glm::two_pi<double>() / segments, dLat = glm::pi<double>() / rings;
    return 1.0 - std::cos(0.5 * std::acos(std::cos(dLat) * std::cos(dLon)));
}
const float kChordal = static_cast<float>(chordalError(kSegments, kRings));

Mesh scaled(Mesh mesh, float radius) {
    for (Vertex& v : mesh.vertices) v.position *= radius;
    return mesh;
}

bool isDegenerate(const Triangle& t) { return glm::cross(t.b - t.a, t.c - t.a) == glm::vec3(0.0f); }

struct ReferenceHit {
    double t;
    std::uint32_t triangle;
};

// Two-sided Möller-Trumbore in double over every triangle: slow, independent
// of the BVH and of the watertight test.
std::optional<ReferenceHit> bruteForceHit(const Mesh& mesh, const Ray& ray, double tMin, double tMax) {
    std::optional<ReferenceHit> best;
    const glm::dvec3 o(ray.origin), d(ray.direction);
    for (std::size_t i = 0; i < triangleCount(mesh); ++i) {
        const Triangle tri = triangle(mesh, i);
        if (isDegenerate(tri)) continue;
        const glm::dvec3 a(tri.a), e1 = glm::dvec3(tri.b) - a, e2 = glm::dvec3(tri.c) - a;
        const glm::dvec3 p = glm::cross(d, e2), s = o - a, q = glm::cross(s, e1);
        const double det = glm::dot(e1, p);
        if (det == 0.0) continue;
        const double u = glm::dot(s, p) / det, v = glm::dot(d, q) / det, t = glm::dot(e2, q) / det;
        if (u < 0.0 || v < 0.0 || u + v > 1.0 || t < tMin || t > tMax) continue;
        if (!best || t < best->t) best = ReferenceHit{t, static_cast<std::uint32_t>(i)};
    }
    return best;
}

double segmentDistance(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 ab = b - a;
    const double s = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(p - (a + s * ab));
}

// Point/triangle distance the plain way: to the plane if the foot falls
// inside, else to the nearest edge.
double referenceDistance(glm::vec3 point, const Triangle& tri) {
    const glm::dvec3 p(point), a(tri.a), b(tri.b), c(tri.c);
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    const glm::dvec3 foot = p - glm::dot(p - a, n) * n;
    const bool inside = glm::dot(glm::cross(b - a, foot - a), n) >= 0.0 &&
                        glm::dot(glm::cross(c - b, foot - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, foot - c), n) >= 0.0;
    if (inside) return std::abs(glm::dot(p - a, n));
    return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}

// Directions spread over the sphere (a Fibonacci spiral), plus the axes, which
// include both poles and the seam at -Z.
std::vector<glm::vec3> sphereDirections(int count) {
    std::vector<glm::vec3> dirs{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const double golden = glm::pi<double>() * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / count, r = std::sqrt(1.0 - y * y);
        dirs.push_back(glm::vec3(glm::dvec3(r * std::cos(golden * i), y, r * std::sin(golden * i))));
    }
    return dirs;
}

glm::vec3 perpendicular(glm::vec3 d) {
    const glm::vec3 helper = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(d, helper));
}

template <int N> bool isFinite(glm::vec<N, float> v) {
    return glm::all(glm::lessThan(glm::abs(v), glm::vec<N, float>(INFINITY))); // false for NaN too
}
bool isFinite(const MeshHit& h) {
    return std::isfinite(h.t) && isFinite(h.position) && isFinite(h.normal) && isFinite(h.uv) &&
           isFinite(h.barycentric);
}

TEST(MeshBvhSphere, ChordalErrorBoundsTheMesh) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    double deepest = 0.0;
    for (std::size_t i = 0; i < triangleCount(mesh); ++i)
        deepest = std::max(deepest, 1.0 - referenceDistance(glm::vec3(0.0f), triangle(mesh, i)));
    EXPECT_LE(deepest, kChordal + 1e-6);
    EXPECT_GT(deepest, 0.9 * kChordal) << "the bound is meant to be tight, not merely safe";
    EXPECT_GT(deepest, 1.0 - std::cos(glm::pi<double>() / kSegments)) << "1 - cos(pi/S) alone would be too tight";
}

class MeshBvhSphereRadius : public testing::TestWithParam<float> {};
INSTANTIATE_TEST_SUITE_P(Radii, MeshBvhSphereRadius, testing::Values(0.25f, 1.0f, 4.0f));

TEST_P(MeshBvhSphereRadius, RayTowardCentreHitsWithinChordalError) {
    const float radius = GetParam();
    const Mesh mesh = scaled(makeUvSphere(kSegments, kRings), radius);
    const MeshBvh bvh(mesh);
    for (glm::vec3 dir : sphereDirections(500)) {
        // A non-unit direction: t stays in units of it.
        const Ray ray{3.0f * radius * dir, -0.5f * dir};
        const auto hit = bvh.firstHit(ray);
        ASSERT_TRUE(hit) << "dir " << dir.x << " " << dir.y << " " << dir.z;
        const float r = glm::length(hit->position);
        EXPECT_GE(r, radius * (1.0f - kChordal) * (1.0f - 1e-6f));
        EXPECT_LE(r, radius * (1.0f + 1e-6f));
        EXPECT_NEAR(0.5f * hit->t, 3.0f * radius - r, 1e-5f * radius);
        EXPECT_TRUE(hit->frontFacing);
        EXPECT_GT(glm::dot(hit->normal, dir), 0.999f);
    }
}

TEST_P(MeshBvhSphereRadius, RayPassingOutsideMisses) {
    const float radius = GetParam();
    const Mesh mesh = scaled(makeUvSphere(kSegments, kRings), radius);
    const MeshBvh bvh(mesh);
    for (glm::vec3 dir : sphereDirections(300)) {
        // 1.05, not 1.01: vertices lie on the sphere, so any margin beyond
        // float noise would do; 5% keeps the test about picking, not rounding.
        const glm::vec3 offset = 1.05f * radius * perpendicular(dir);
        EXPECT_FALSE(bvh.firstHit({offset - 3.0f * radius * dir, dir}));
        EXPECT_FALSE(bvh.firstHit({3.0f * radius * dir, dir})) << "pointing away";
    }
}

TEST_P(MeshBvhSphereRadius, GrazingRaysHitOnTheSurfaceOrMiss) {
    const float radius = GetParam();
    const Mesh mesh = scaled(makeUvSphere(kSegments, kRings), radius);
    const MeshBvh bvh(mesh);
    int hits = 0, misses = 0;
    for (glm::vec3 dir : sphereDirections(200)) {
        for (float offset : {0.99f, 0.997f, 0.999f, 0.9995f, 0.9999f, 1.0f, 1.0001f, 1.001f}) {
            const Ray ray{offset * radius * perpendicular(dir) - 3.0f * radius * dir, dir};
            const auto hit = bvh.firstHit(ray);
            if (!hit) {
                ++misses;
                continue;
            }
            ++hits;
            ASSERT_TRUE(isFinite(*hit));
            const float r = glm::length(hit->position);
            EXPECT_GE(r, radius * (1.0f - kChordal) * (1.0f - 1e-6f));
            EXPECT_LE(r, radius * (1.0f + 1e-6f));
            EXPECT_LT(glm::distance(hit->position, ray.origin + hit->t * ray.direction), 1e-5f * radius);
            EXPECT_GE(hit->barycentric.x, 0.0f);
            EXPECT_GE(hit->barycentric.y, 0.0f);
            EXPECT_LE(hit->barycentric.x + hit->barycentric.y, 1.0f + 1e-6f);
        }
    }
    EXPECT_GT(hits, 0);
    EXPECT_GT(misses, 0);
}

TEST_P(MeshBvhSphereRadius, OriginInsideHitsTheFarSide) {
    const float radius = GetParam();
    const Mesh mesh = scaled(makeUvSphere(kSegments, kRings), radius);
    const MeshBvh bvh(mesh);
    for (glm::vec3 dir : sphereDirections(300)) {
        const auto hit = bvh.firstHit({glm::vec3(0.0f), radius * dir});
        ASSERT_TRUE(hit);
        EXPECT_GE(hit->t, 1.0f - kChordal - 1e-6f);
        EXPECT_LE(hit->t, 1.0f + 1e-6f);
        EXPECT_FALSE(hit->frontFacing);
    }
}

TEST(MeshBvhSphere, ObjectSpaceRayGivesWorldT) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), {1, 2, 3}), glm::vec3(2.0f));
    const glm::mat4 toObject = glm::inverse(model);
    const Ray world{{1, 2, 10}, {0, 0, -1}};
    const Ray object{glm::vec3(toObject * glm::vec4(world.origin, 1)),
                     glm::vec3(toObject * glm::vec4(world.direction, 0))};
    const auto hit = bvh.firstHit(object);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 7.0f - 2.0f * glm::length(hit->position), 1e-5f) << "t is the world distance";
}

TEST(MeshBvhSphere, HitCarriesUvNormalAndBarycentrics) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    const auto front = bvh.firstHit({{0.01f, 0.02f, 3}, {0, 0, -1}});
    ASSERT_TRUE(front);
    EXPECT_NEAR(front->uv.x, 0.5f, 0.01f) << "u = 0.5 faces +Z";
    EXPECT_NEAR(front->uv.y, 0.5f, 0.01f);
    EXPECT_NEAR(glm::length(front->normal), 1.0f, 1e-6f);
    const std::uint32_t* idx = &mesh.indices[3 * front->triangle];
    const float b1 = front->barycentric.x, b2 = front->barycentric.y;
    const glm::vec3 p = (1 - b1 - b2) * mesh.vertices[idx[0]].position + b1 * mesh.vertices[idx[1]].position +
                        b2 * mesh.vertices[idx[2]].position;
    EXPECT_LT(glm::distance(p, front->position), 1e-6f);
    const auto north = bvh.firstHit({{0.01f, 3, 0.02f}, {0, -1, 0}});
    ASSERT_TRUE(north);
    EXPECT_GT(north->uv.y, 0.96f) << "v = 1 is the north pole";
}

// Rays aimed exactly at what neighbouring triangles share: with a test that
// is not watertight a few of these slip between the two sides.
TEST(MeshBvhWatertight, RaysThroughSphereVerticesAndEdgesHit) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    int missed = 0, rays = 0;
    for (std::size_t i = 0; i < triangleCount(mesh); ++i) {
        const Triangle t = triangle(mesh, i);
        for (glm::vec3 target : {t.a, 0.5f * (t.a + t.b), 0.5f * (t.b + t.c), 0.5f * (t.c + t.a)}) {
            ++rays;
            // From off to one side, so the ray crosses the edge at a slant.
            const glm::vec3 origin = 3.0f * target + glm::vec3(0.31f, 0.17f, 0.05f);
            if (!bvh.firstHit({origin, target - origin})) ++missed;
        }
    }
    EXPECT_EQ(missed, 0) << "of " << rays;
}

struct BoxRay {
    const char* name;
    Ray ray;
    float t; // expected
};

TEST(MeshBvhWatertight, RaysThroughBoxEdgesAndCornersHit) {
    const Mesh mesh = makeBox();
    const MeshBvh bvh(mesh);
    const BoxRay cases[] = {
        {"face centre", {{0, 0, 2}, {0, 0, -1}}, 1.5f},
        {"diagonal shared by a face's two triangles", {{0.25f, 0.25f, 2}, {0, 0, -1}}, 1.5f},
        {"diagonal, other end", {{-0.375f, -0.375f, 2}, {0, 0, -1}}, 1.5f},
        {"cube edge between +X and +Y faces", {{1.5f, 1.5f, 0.1f}, {-1, -1, 0}}, 1.0f},
        {"cube edge, head on to +Z", {{0.5f, 0.2f, 2}, {0, 0, -1}}, 1.5f},
        {"corner", {{2, 2, 2}, {-1, -1, -1}}, 1.5f},
        {"corner, head on to +Y", {{-0.5f, 3, 0.5f}, {0, -1, 0}}, 2.5f},
        {"corner shared by the face's two triangles", {{0.5f, 0.5f, 2}, {0, 0, -1}}, 1.5f},
    };
    for (const BoxRay& c : cases) {
        const auto hit = bvh.firstHit(c.ray);
        ASSERT_TRUE(hit) << c.name;
        EXPECT_NEAR(hit->t, c.t, 1e-6f) << c.name;
        EXPECT_TRUE(hit->frontFacing) << c.name;
    }
}

TEST(MeshBvhWatertight, SweepAlongTheBoxDiagonalNeverSlipsThrough) {
    const Mesh mesh = makeBox();
    const MeshBvh bvh(mesh);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> along(-0.5f, 0.5f), tilt(-0.3f, 0.3f);
    for (int i = 0; i < 2000; ++i) {
        // Aim at a point on the +Z face's diagonal x = y from a random side.
        const glm::vec3 target{along(rng), 0.0f, 0.5f};
        const glm::vec3 onDiagonal{target.x, target.x, 0.5f};
        const glm::vec3 dir{tilt(rng), tilt(rng), -1.0f};
        ASSERT_TRUE(bvh.firstHit({onDiagonal - 2.0f * dir, dir})) << i;
    }
}

TEST(MeshBvhLimits, TMaxAndTMinClipTheRay) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    const Ray ray{{0.01f, 0.02f, 3}, {0, 0, -1}};
    EXPECT_FALSE(bvh.firstHit(ray, 0.0f, 1.5f)) << "stops short of the surface at t ~ 2";
    const auto near = bvh.firstHit(ray, 0.0f, 2.5f);
    ASSERT_TRUE(near);
    EXPECT_NEAR(near->t, 2.0f, kChordal);
    const auto far = bvh.firstHit(ray, 2.5f);
    ASSERT_TRUE(far);
    EXPECT_NEAR(far->t, 4.0f, kChordal);
    EXPECT_FALSE(far->frontFacing);
    EXPECT_FALSE(bvh.firstHit(ray, 3.0f, 2.0f)) << "empty interval";
}

TEST(MeshBvhLimits, SegmentsHitOnlyWhenTheyReachTheSurface) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    const auto segment = [&](glm::vec3 p0, glm::vec3 p1) { return bvh.firstHit({p0, p1 - p0}, 0.0f, 1.0f); };
    EXPECT_FALSE(segment({0.1f, 0, 1.5f}, {0.1f, 0, 1.2f}));
    EXPECT_FALSE(segment({0.1f, 0, 0.5f}, {0.1f, 0, 0.3f})) << "wholly inside";
    const auto hit = segment({0.1f, 0, 1.1f}, {0.1f, 0, 0.9f});
    ASSERT_TRUE(hit);
    EXPECT_GT(hit->t, 0.0f);
    EXPECT_LT(hit->t, 1.0f);
    EXPECT_NEAR(glm::length(hit->position), 1.0f, kChordal);
}

TEST(MeshBvhLimits, BadRaysAndDegenerateTrianglesNeverHit) {
    const Mesh sphere = makeUvSphere(8, 4);
    const MeshBvh bvh(sphere);
    EXPECT_FALSE(bvh.firstHit({{0, 0, 3}, {0, 0, 0}})) << "zero direction";
    EXPECT_FALSE(bvh.firstHit({{0, 0, 3}, {0, NAN, -1}}));
    EXPECT_FALSE(bvh.firstHit({{0, 0, 3}, {0, 0, -INFINITY}}));

    // A zero-area triangle in front of a real one: the ray goes through it.
    Mesh mesh;
    const glm::vec3 n{0, 0, 1};
    for (glm::vec3 p : {glm::vec3(-1, 0, 1), glm::vec3(1, 0, 1), glm::vec3(0, 0, 1), glm::vec3(-1, -1, 0),
                        glm::vec3(1, -1, 0), glm::vec3(0, 1, 0)})
        mesh.vertices.push_back({p, n, {1, 0, 0, 1}, {0, 0}});
    mesh.indices = {0, 1, 2, 3, 4, 5};
    const MeshBvh withSliver(mesh);
    const auto hit = withSliver.firstHit({{0, 0, 2}, {0, 0, -1}});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->triangle, 1u);
    EXPECT_NEAR(hit->t, 2.0f, 1e-6f);

    mesh.indices = {0, 1, 2};
    const MeshBvh onlySliver(mesh);
    EXPECT_FALSE(onlySliver.firstHit({{0, 0, 2}, {0, 0, -1}}));
    EXPECT_FALSE(onlySliver.firstHit({{-2, 0, 1}, {1, 0, 0}})) << "along the sliver";
}

// A sliver has no area but a place: the triangles near a point include it,
// as the crater stamp needs for a UV sphere's poles, where one triangle of
// each quad has two corners at the pole.
TEST(MeshBvhLimits, SliversAreNearWhatTheyTouch) {
    Mesh mesh;
    for (glm::vec3 p : {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0), glm::vec3(0.3f, 0.9f, 0)})
        mesh.vertices.push_back({p, glm::normalize(p), {1, 0, 0, 1}, {0, 0}});
    mesh.indices = {0, 1, 2};
    const MeshBvh bvh(mesh);
    std::vector<std::uint32_t> near;
    bvh.trianglesNear({0.15f, 0.95f, 0.1f}, 0.11f, near);
    EXPECT_EQ(near, std::vector<std::uint32_t>{0});
    bvh.trianglesNear({0.15f, 0.95f, 0.1f}, 0.09f, near);
    EXPECT_TRUE(near.empty()) << "0.1 from the sliver's middle";
    bvh.trianglesNear({0, 1.2f, 0}, 0.21f, near);
    EXPECT_EQ(near, std::vector<std::uint32_t>{0}) << "beyond the doubled corner";
}

TEST(MeshSphere, EveryTexelBelongsToATriangle) {
    // The UV triangles tile [0, 1]^2 with no gap: their areas sum to 1.
    const Mesh mesh = makeUvSphere(16, 8);
    double area = 0.0;
    for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
        const glm::vec2 a = mesh.vertices[mesh.indices[3 * t]].uv, b = mesh.vertices[mesh.indices[3 * t + 1]].uv,
                        c = mesh.vertices[mesh.indices[3 * t + 2]].uv;
        area += 0.5 * std::abs(double((b - a).x * (c - a).y - (b - a).y * (c - a).x));
    }
    EXPECT_NEAR(area, 1.0, 1e-6);
    EXPECT_EQ(mesh.vertices.front().position, glm::vec3(0, -1, 0)) << "the pole's copies coincide";
}

// The UV rectangle's sides are the sphere's only UV borders: a triangle is
// on the border exactly when one of its edges runs along u = 0, u = 1, v = 0
// or v = 1, where no other triangle continues it in the map.
TEST(MeshSphere, UvBorderIsTheMapsEdge) {
    const Mesh mesh = makeUvSphere(16, 8);
    const std::vector<bool> border = trianglesOnUvBorder(mesh);
    ASSERT_EQ(border.size(), triangleCount(mesh));
    int onBorder = 0;
    for (std::size_t t = 0; t < triangleCount(mesh); ++t) {
        bool alongSide = false;
        for (int i = 0; i < 3; ++i) {
            const glm::vec2 a = mesh.vertices[mesh.indices[3 * t + i]].uv;
            const glm::vec2 b = mesh.vertices[mesh.indices[3 * t + (i + 1) % 3]].uv;
            for (int axis = 0; axis < 2; ++axis)
                for (float side : {0.0f, 1.0f}) alongSide = alongSide || (a[axis] == side && b[axis] == side);
        }
        EXPECT_EQ(border[t], alongSide) << "triangle " << t;
        onBorder += border[t];
    }
    // At least a row at each pole, as many as there are segments.
    EXPECT_GE(onBorder, 2 * 16);
}

TEST(MeshBvhSphere, BoundsAreTheUnitCube) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(bvh.boundsMin()[i], -1.0f, 1e-6f);
        EXPECT_NEAR(bvh.boundsMax()[i], 1.0f, 1e-6f);
    }
}

struct MeshCase {
    const char* name;
    Mesh mesh;
};

// Overlapping triangles of every size and slant: boxes that overlap and a
// mesh that is neither closed nor convex, which the sphere and box are.
Mesh triangleSoup() {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> centre(-1.0f, 1.0f), size(0.01f, 0.6f), unit(-1.0f, 1.0f);
    Mesh mesh;
    for (std::uint32_t i = 0; i < 600; ++i) {
        const glm::vec3 c{centre(rng), centre(rng), centre(rng)};
        const float s = size(rng);
        for (int k = 0; k < 3; ++k)
            mesh.vertices.push_back({c + s * glm::vec3(unit(rng), unit(rng), unit(rng)), {0, 0, 1}, {1, 0, 0, 1}, {}});
        mesh.indices.insert(mesh.indices.end(), {3 * i, 3 * i + 1, 3 * i + 2});
    }
    return mesh;
}

class MeshBvhVsBruteForce : public testing::TestWithParam<int> {
protected:
    static MeshCase meshCase(int i) {
        switch (i) {
        case 0: return {"sphere 64x32", makeUvSphere(kSegments, kRings)};
        case 1: return {"sphere 7x5", scaled(makeUvSphere(7, 5), 1.3f)};
        case 2: return {"box", makeBox()};
        default: return {"triangle soup", triangleSoup()};
        }
    }
};
INSTANTIATE_TEST_SUITE_P(Meshes, MeshBvhVsBruteForce, testing::Values(0, 1, 2, 3));

TEST_P(MeshBvhVsBruteForce, FirstHitMatches) {
    const MeshCase c = meshCase(GetParam());
    const MeshBvh bvh(c.mesh);
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f), aim(-1.2f, 1.2f), scale(0.5f, 2.0f), unit(0.0f, 1.0f);
    int hits = 0;
    for (int i = 0; i < 10000; ++i) {
        const glm::vec3 origin{coord(rng), coord(rng), coord(rng)};
        const glm::vec3 target{aim(rng), aim(rng), aim(rng)};
        const Ray ray{origin, scale(rng) * glm::normalize(target - origin)};
        const float tMax = unit(rng) < 0.2f ? 3.0f * unit(rng) : INFINITY;
        const auto got = bvh.firstHit(ray, 0.0f, tMax);
        const auto want = bruteForceHit(c.mesh, ray, 0.0, tMax);
        ASSERT_EQ(got.has_value(), want.has_value()) << c.name << " ray " << i;
        if (!got) continue;
        ++hits;
        const double tolerance = 1e-5 * std::max(1.0, want->t);
        ASSERT_NEAR(got->t, want->t, tolerance) << c.name << " ray " << i;
        if (got->triangle != want->triangle) {
            // Through a shared edge either side is right, at the same t.
            const Triangle other = triangle(c.mesh, want->triangle);
            EXPECT_LT(referenceDistance(got->position, other), 1e-5) << c.name << " ray " << i;
        }
    }
    EXPECT_GT(hits, 1000) << c.name << ": the rays should exercise hits, not just misses";
}

TEST_P(MeshBvhVsBruteForce, TrianglesNearMatches) {
    const MeshCase c = meshCase(GetParam());
    const MeshBvh bvh(c.mesh);
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> coord(-1.5f, 1.5f), radius(0.0f, 0.5f);
    std::vector<std::uint32_t> got;
    for (int i = 0; i < 500; ++i) {
        const glm::vec3 center{coord(rng), coord(rng), coord(rng)};
        const float r = i == 0 ? 0.0f : radius(rng);
        bvh.trianglesNear(center, r, got);
        ASSERT_TRUE(std::is_sorted(got.begin(), got.end()));
        for (std::uint32_t t = 0; t < triangleCount(c.mesh); ++t) {
            const Triangle tri = triangle(c.mesh, t);
            if (isDegenerate(tri)) continue;
            const double d = referenceDistance(center, tri);
            if (std::abs(d - r) < 1e-5) continue; // on the boundary float and double may differ
            const bool found = std::binary_search(got.begin(), got.end(), t);
            ASSERT_EQ(found, d <= r) << c.name << " centre " << i << " triangle " << t << " distance " << d;
        }
    }
}

TEST(MeshBvhNear, CraterAtTheSeamReachesBothSides) {
    const Mesh mesh = makeUvSphere(kSegments, kRings);
    const MeshBvh bvh(mesh);
    std::vector<std::uint32_t> near;
    bvh.trianglesNear({0, 0, -1}, 0.15f, near); // lon = 0: u = 0 on one side, u = 1 on the other
    int lowU = 0, highU = 0;
    for (std::uint32_t t : near) {
        float u = 0.0f;
        for (int k = 0; k < 3; ++k) u += mesh.vertices[mesh.indices[3 * t + k]].uv.x / 3.0f;
        (u < 0.5f ? lowU : highU)++;
    }
    EXPECT_GT(lowU, 0);
    EXPECT_GT(highU, 0);
    EXPECT_EQ(lowU, highU) << "the seam runs through the centre, so the two sides mirror";
}

} // namespace
} // namespace dimple
