// Picking and sweep costs on the mirror ball's mesh: the crosshair ray (one a
// frame), projectile steps (thousands a second), the crater's triangle set,
// and the build a mesh swap pays once.

#include "scene/mesh.h"
#include "sim/mesh_bvh.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace dimple {
namespace {

constexpr std::size_t kRays = 1024; // cycled through, so one lucky ray does not set the figure

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> g;
    return glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
}

const Mesh& sphere() {
    static const Mesh mesh = makeUvSphere(64, 32);
    return mesh;
}

// From a camera 6 units away, aimed at points on the ball's disc: all hit.
std::vector<Ray> cameraRays() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> disc(-0.65f, 0.65f);
    const glm::vec3 eye{0.0f, 0.6f, 6.0f};
    std::vector<Ray> rays;
    for (std::size_t i = 0; i < kRays; ++i) rays.push_back({eye, glm::vec3(disc(rng), disc(rng), 0.0f) - eye});
    return rays;
}

// Through the bounding cube's corners but past the ball: every one misses,
// after descending into the root at least.
std::vector<Ray> missRays() {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> corner(0.8f, 0.95f);
    const glm::vec3 eye{0.0f, 0.6f, 6.0f};
    std::vector<Ray> rays;
    for (std::size_t i = 0; i < kRays; ++i) {
        const float sx = (i & 1) ? 1.0f : -1.0f, sy = (i & 2) ? 1.0f : -1.0f;
        rays.push_back({eye, glm::vec3(sx * corner(rng), sy * corner(rng), 0.0f) - eye});
    }
    return rays;
}

// Projectile steps of length 0.2 in a shell around the ball; most miss.
std::vector<Ray> projectileSteps() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> shell(0.9f, 1.6f);
    std::vector<Ray> steps;
    for (std::size_t i = 0; i < kRays; ++i) steps.push_back({shell(rng) * randomUnit(rng), 0.2f * randomUnit(rng)});
    return steps;
}

void runRays(benchmark::State& state, const MeshBvh& bvh, const std::vector<Ray>& rays, float tMax) {
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        const auto hit = bvh.firstHit(rays[i++ % kRays], 0.0f, tMax);
        hits += hit.has_value();
        benchmark::DoNotOptimize(hit);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["hit_fraction"] = double(hits) / double(state.iterations());
}

void runRays(benchmark::State& state, const std::vector<Ray>& rays, float tMax) {
    runRays(state, MeshBvh(sphere()), rays, tMax);
}

void BM_FirstHitCameraRay(benchmark::State& state) { runRays(state, cameraRays(), INFINITY); }
BENCHMARK(BM_FirstHitCameraRay);

void BM_FirstHitMiss(benchmark::State& state) { runRays(state, missRays(), INFINITY); }
BENCHMARK(BM_FirstHitMiss);

void BM_FirstHitProjectileStep(benchmark::State& state) { runRays(state, projectileSteps(), 1.0f); }
BENCHMARK(BM_FirstHitProjectileStep);

// The crosshair's pick on a mesh mirror of a million triangles (a 1000 x 500
// UV sphere), the README's figure against a frame's budget. The tree is
// built once: the benchmark runs this function several times.
void BM_FirstHitCameraRayMillionTriangles(benchmark::State& state) {
    static const Mesh mesh = makeUvSphere(1000, 500);
    static const MeshBvh bvh(mesh);
    runRays(state, bvh, cameraRays(), INFINITY);
    state.counters["triangles"] = double(triangleCount(mesh));
}
BENCHMARK(BM_FirstHitCameraRayMillionTriangles);

void BM_BuildBvh(benchmark::State& state) {
    const int segments = static_cast<int>(state.range(0));
    const Mesh mesh = makeUvSphere(segments, segments / 2);
    for (auto _ : state) {
        MeshBvh bvh(mesh);
        benchmark::DoNotOptimize(bvh);
    }
    state.counters["triangles"] = double(triangleCount(mesh));
}
BENCHMARK(BM_BuildBvh)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

void BM_TrianglesNear(benchmark::State& state) {
    const MeshBvh bvh(sphere());
    std::mt19937 rng(4);
    std::vector<glm::vec3> centres;
    for (std::size_t i = 0; i < kRays; ++i) centres.push_back(randomUnit(rng));
    std::vector<std::uint32_t> near;
    std::size_t i = 0, found = 0;
    for (auto _ : state) {
        bvh.trianglesNear(centres[i++ % kRays], 0.15f, near);
        found += near.size();
        benchmark::DoNotOptimize(near.data());
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["triangles_found"] = double(found) / double(state.iterations());
}
BENCHMARK(BM_TrianglesNear);

} // namespace
} // namespace dimple
