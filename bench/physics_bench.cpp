// The projectile step with a thousand in flight: mostly missing (the
// bounding-sphere test turns most away before the BVH), and converging on
// the ball so a few land every step. Each iteration simulates one second
// (240 steps) of freshly fired shots in the demo scene; items are
// projectile-steps.

#include "scene/mesh.h"
#include "sim/projectiles.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace dimple {
namespace {

constexpr int kProjectiles = 1000;

// The renderer's mirror mesh (render/renderer.cpp).
const MeshBvh& mirrorBvh() {
    static const Mesh mesh = makeUvSphere(128, 64);
    static const MeshBvh bvh(mesh);
    return bvh;
}

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> g;
    return glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
}

// From the camera, past the ball on every side by 1.1 to 3 radii, rising so
// the floor does not stop them: the pre-test passes for some, the mesh is
// never hit.
std::vector<Shot> missingShots(const Scene& scene) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> offset(1.1f, 3.0f), angle(0.0f, 3.14159f);
    std::vector<Shot> shots;
    for (int i = 0; i < kProjectiles; ++i) {
        const float a = angle(rng), r = offset(rng) * scene.mirrors[0].radius;
        const glm::vec3 past = scene.mirrors[0].center + r * glm::vec3(std::cos(a), std::sin(a), 0.0f);
        shots.push_back({scene.camera.position, past - scene.camera.position});
    }
    return shots;
}

// From all around, 2 to 22 m out, at the ball's centre: at 20 m/s they
// arrive spread over the second, a few every step.
std::vector<Shot> convergingShots(const Scene& scene) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> distance(2.0f, 22.0f);
    std::vector<Shot> shots;
    for (int i = 0; i < kProjectiles; ++i) {
        glm::vec3 dir = randomUnit(rng);
        dir.y = std::abs(dir.y); // above the floor
        const glm::vec3 from = scene.mirrors[0].center + distance(rng) * dir;
        shots.push_back({from, scene.mirrors[0].center - from});
    }
    return shots;
}

void runSecond(benchmark::State& state, const std::vector<Shot>& shots, float gravity) {
    const Scene scene = demoScene();
    const MirrorBody mirror{mirrorBvh(), mirrorModel(scene.mirrors[0])};
    ProjectileSettings settings;
    settings.gravity = gravity;
    std::vector<Impact> impacts;
    std::size_t hits = 0;
    for (auto _ : state) {
        Projectiles sim(settings);
        for (const Shot& shot : shots) sim.fire(shot, 0.0);
        impacts.clear();
        for (int step = 1; step <= 240; ++step)
            sim.advanceTo(step * kProjectileStepS, scene, std::span(&mirror, 1), impacts);
        hits += impacts.size();
        benchmark::DoNotOptimize(impacts.data());
    }
    state.SetItemsProcessed(state.iterations() * 240 * kProjectiles);
    state.counters["impacts_per_second"] = double(hits) / double(state.iterations());
    // Seconds per step of all thousand: what a frame pays per step it runs.
    state.counters["s_per_step"] = benchmark::Counter(double(state.iterations()) * 240.0,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_StepThousandMostlyMissing(benchmark::State& state) { runSecond(state, missingShots(demoScene()), 0.0f); }
BENCHMARK(BM_StepThousandMostlyMissing)->Unit(benchmark::kMillisecond);

void BM_StepThousandConverging(benchmark::State& state) { runSecond(state, convergingShots(demoScene()), 0.0f); }
BENCHMARK(BM_StepThousandConverging)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace dimple
