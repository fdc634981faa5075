// The capture's per-frame CPU work: culling objects against the six face
// frusta and deciding which faces are stale.

#include "core/capture_tracker.h"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

std::vector<dimple::TrackedObject> crowd(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-30.0f, 30.0f);
    std::vector<dimple::TrackedObject> out;
    for (int i = 0; i < n; ++i)
        out.push_back(
            {dimple::trackedId(std::size_t(i), 0), {{pos(rng), pos(rng) * 0.1f, pos(rng)}, 0.5f}, std::uint64_t(i)});
    return out;
}

void BM_FrustumCull1000(benchmark::State& state) {
    const auto objects = crowd(1000, 1);
    const dimple::Frustum f = dimple::frustumOf(dimple::cubeFaceProjection(0.5f) * dimple::cubeFaceView({0, 1, 0}, 0));
    for (auto _ : state) {
        int visible = 0;
        for (const auto& o : objects) visible += dimple::intersects(f, o.bounds);
        benchmark::DoNotOptimize(visible);
    }
    state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_FrustumCull1000);

// A third of 1,000 objects move each frame, as in scenes/crowd-1000.json.
void BM_StaleFaces1000(benchmark::State& state) {
    auto objects = crowd(1000, 2);
    dimple::CaptureTracker tracker;
    const dimple::CaptureSetup setup{{0, 1, 0}, 0.5f, 256, 1};
    tracker.staleFaces(setup, objects);
    float t = 0.0f;
    for (auto _ : state) {
        t += 0.01f;
        for (std::size_t i = 0; i < objects.size(); i += 3) objects[i].bounds.center.y = t;
        benchmark::DoNotOptimize(tracker.staleFaces(setup, objects));
    }
}
BENCHMARK(BM_StaleFaces1000);

} // namespace
