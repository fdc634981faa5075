// Hours of denting, compressed: many craters and frames through the same
// editor and renderer the window uses, with the GL object count and resident
// memory sampled after warm-up and at the end. The 10,000 craters
// and 5,000 frames by default (seconds in a release build); a longer soak
// sets DIMPLE_SOAK_CRATERS and DIMPLE_SOAK_FRAMES.

#include "gl/gl_fixture.h"

#include "app/surface_editor.h"
#include "gl/object.h"
#include "scene/normal_map_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace dimple::test {
namespace {

int envCount(const char* name, int fallback) {
    const char* value = std::getenv(name);
    return value ? std::max(1, std::atoi(value)) : fallback;
}

double residentMiB() {
    long pages = 0, resident = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Spread over the sphere (golden-angle spiral), so craters overlap and the
// undo history fills, as a long session would.
glm::vec3 craterDirection(int i) {
    const float y = 1.0f - 2.0f * (float(i % 997) + 0.5f) / 997.0f;
    const float r = std::sqrt(1.0f - y * y);
    const float a = 2.39996323f * float(i);
    return {r * std::cos(a), y, r * std::sin(a)};
}

using SoakTest = GlTest;

// ASan keeps freed memory in quarantine, so resident size says nothing there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentSizeMeaningful = false;
#else
constexpr bool kResidentSizeMeaningful = true;
#endif

TEST_F(SoakTest, ManyCratersAndFramesKeepGlObjectsAndMemoryFlat) {
    const int craters = envCount("DIMPLE_SOAK_CRATERS", 10000);
    const int frames = std::max(envCount("DIMPLE_SOAK_FRAMES", 5000), 8);
    const Scene scene = demoScene();
    render::Renderer renderer({64}, flatNormalMap(1024, 512));
    render::OffscreenTarget target(320, 180);
    const auto draw = [&](int f) {
        // Time moves, so the orbiting objects move and the cube is captured again.
        const render::FrameContext frame{
            .scene = scene, .timeS = f / 60.0, .camera = sceneCamera(scene), .size = {320, 180}};
        renderer.render(frame, target.target());
    };
    draw(0);
    const int beforeEdits = gl::liveObjectCount();

    // The undo history (100 steps) holds a texture per patch rectangle, so
    // the count moves with where the last craters fell: compare peaks.
    int peakFirstHalf = 0, peakSecondHalf = 0;
    double residentAtHalf = 0.0, residentAtEnd = 0.0;
    {
        app::SurfaceEditor editor(renderer, "soak_unused.png", {});
        for (int f = 0, pressed = 0; f < frames; ++f) {
            for (const int due = int((long(f) + 1) * craters / frames); pressed < due; ++pressed) {
                ASSERT_TRUE(editor.pressCraters(scene, {craterDirection(pressed)}).ok()) << "crater " << pressed;
            }
            draw(f);
            int& peak = 2 * f < frames ? peakFirstHalf : peakSecondHalf;
            peak = std::max(peak, gl::liveObjectCount());
            if (2 * f + 2 == frames) residentAtHalf = residentMiB();
        }
        render::readPixels(target.target());
        // Inside the editor's scope: its undo history is still held, as it
        // was at half way.
        residentAtEnd = residentMiB();
    }
    std::printf("soak: %d craters, %d frames; GL objects %d before edits, peak %d / %d in each half, %d after; "
                "resident %.1f MiB at half, %.1f MiB at end\n",
                craters, frames, beforeEdits, peakFirstHalf, peakSecondHalf, gl::liveObjectCount(), residentAtHalf,
                residentAtEnd);
    EXPECT_EQ(gl::liveObjectCount(), beforeEdits);
    // A few textures either way is where craters fell; a leak of one object
    // per crater or frame would be hundreds.
    EXPECT_LE(peakSecondHalf, peakFirstHalf + 8);
    // Between the two samples come half the craters and frames (5,000 and
    // 2,500 at the defaults), with the undo history already full. Allocator
    // and driver caches wobble by a few MiB; 24 MiB over 5,000 craters is 5
    // KiB each, less than one crater's kept texels (a 0.15 m crater on this
    // 1024-wide map keeps about 3,000 texels of 8 bytes): a history that
    // stopped letting go of its oldest steps would show several times over.
    if (kResidentSizeMeaningful) {
        EXPECT_LT(residentAtEnd - residentAtHalf, 24.0);
    }
}

} // namespace
} // namespace dimple::test
