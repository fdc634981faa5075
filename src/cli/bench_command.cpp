#include "app/session.h"
#include "app/surface_editor.h"
#include "cli/headless.h"
#include "core/pass_timer.h"
#include "core/stats.h"
#include "gl/debug.h"
#include "gl/fenced_time.h"
#include "render/renderer.h"
#include "render/supersampler.h"
#include "render/surface_edits.h"
#include "scene/scene_json.h"

#include <epoxy/gl.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace dimple::cli {

using app::initialCamera;
using app::orbited;

namespace {

// Each benchmarked frame advances the scene by this much, so moving objects move.
constexpr double kFrameStepS = 1.0 / 60.0;
// Frames rendered before measuring: the first for first-use shader compiles
// and allocations, then two fenced and two with timer queries, which decide
// the clock (core/pass_timer.h).
constexpr int kWarmupFrames = 5;
constexpr int kFirstQueryFrame = -2;

// The window's default crater's proportions.
constexpr float kDepthPerRadius = app::CraterSize{}.depthM / app::CraterSize{}.radiusM;

// Spreads N craters evenly over the run, at directions drawn from a fixed
// seed so runs compare, and times each frame's stamping apart from its
// render. They go through the window's edits, without history.
class CraterRain {
public:
    CraterRain(render::Renderer& renderer, const Scene& scene, int craters, float radiusM, int frames)
        : renderer_(renderer), edits_(renderer, render::History::None), scene_(scene),
          // Depth follows the radius, as the window's +/- keep the shape.
          size_{radiusM, radiusM * kDepthPerRadius}, total_(craters), frames_(frames) {}

    // Milliseconds spent stamping this frame's share (0 when it has none).
    double stampForFrame(int frame, bool measured) {
        if (!measured || total_ == 0) return 0.0;
        const int due = int((long long)(frame + 1) * total_ / frames_);
        if (due <= stamped_) return 0.0;
        return gl::fencedMs([&] {
            for (; stamped_ < due; ++stamped_) {
                const glm::vec3 d{normal_(rng_), normal_(rng_), normal_(rng_)};
                if (auto press = app::craterFromCentre(renderer_, scene_, d, size_)) {
                    edits_.apply(std::move(press).value());
                    texels_.push_back(double(edits_.lastPressTexels()));
                }
            }
        });
    }
    int stamped() const { return stamped_; }
    // Texels each crater rewrote: what its cost follows.
    const std::vector<double>& texels() const { return texels_; }

private:
    const render::Renderer& renderer_;
    render::SurfaceEdits edits_;
    const Scene& scene_;
    app::CraterSize size_;
    int total_, frames_;
    std::vector<double> texels_;
    int stamped_ = 0;
    // A normal distribution per axis gives directions uniform on the sphere.
    std::mt19937 rng_{12345};
    std::normal_distribution<float> normal_;
};

// Timers resolve no finer than a microsecond, and digits past it are noise.
double roundedMs(double ms) { return std::round(ms * 1000.0) / 1000.0; }
// A mean of per-frame counts is fractional; three decimals tell runs apart.
double roundedMean(const std::vector<double>& counts) { return std::round(mean(counts) * 1000.0) / 1000.0; }

// The float's shortest decimal as a double, so that 0.1 is not written
// 0.10000000149011612.
double asWritten(float x) { return std::strtod(fmt::format("{}", x).c_str(), nullptr); }

} // namespace

int runBench(const BenchCommand& command) {
    auto headless = startHeadless(command.scene, command.cubeSize);
    if (!headless) return fail(headless.error());
    app::Session& session = headless->session;
    // The sphere's UV layout is 2:1.
    if (command.normalMapWidth > 0)
        session.normalMap = flatNormalMap(command.normalMapWidth, std::max(command.normalMapWidth / 2, 2));

    render::Renderer renderer(command.cubeSize, session.normalMap, session.scene.mirrors[0]);
    render::OffscreenTarget target(command.scene.size.x, command.scene.size.y);
    render::Supersampler supersampler(command.samples);
    const render::CameraPose startCamera = initialCamera(session.scene);
    CraterRain rain(renderer, session.scene, command.craters, command.craterRadius, command.frames);

    const auto frameAt = [&](double t) {
        return render::FrameContext{session.scene,
                                    t,
                                    orbited(startCamera, session.scene.camera.target, float(t) * command.orbitDegPerS),
                                    command.scene.size,
                                    render::MirrorView::Shaded,
                                    session.scene.mirrors[0].reflections,
                                    !command.noBall};
    };
    // The warm-up runs before time 0, so that its passes do the work the
    // run's do, moving objects moving.
    renderer.setTiming(render::Timing::Finish);
    std::array<double, 4> fencedMs{}, queriedMs{};
    bool queries = false;
    std::vector<double> frameMs, captureMs, mainMs, mirrorMs, presentMs, craterMs;
    std::vector<double> faces, faceTexels, drawCalls, triangles;
    int mirrorReused = 0;
    for (int i = -kWarmupFrames; i < command.frames; ++i) {
        if (i == kFirstQueryFrame) renderer.setTiming(render::Timing::Queries);
        if (i == 0) {
            // Decided on the figures as the report prints them.
            for (std::array<double, 4>* sums : {&fencedMs, &queriedMs})
                for (double& ms : *sums) ms = roundedMs(ms);
            queries = timerQueriesBelievable(queriedMs, fencedMs);
            renderer.setTiming(queries ? render::Timing::Queries : render::Timing::Finish);
        }
        const render::FrameContext frame = frameAt(i * kFrameStepS);
        // One render per frame, so the capture's change tracking sees each
        // frame once. Timed by glFinish, passes are fenced apart and the
        // frame time includes those fences, which on llvmpipe cost little
        // because its passes run to completion anyway.
        const double stampMs = rain.stampForFrame(std::max(i, 0), i >= 0);
        const double ms = gl::fencedMs([&] { supersampler.render(renderer, frame, target.target()); });
        const render::FrameStats& s = supersampler.lastStats();
        if (i < 0) {
            if (i > -kWarmupFrames) {
                std::array<double, 4>& sum = i < kFirstQueryFrame ? fencedMs : queriedMs;
                const std::array<double, 4> passes{s.ms.capture, s.ms.main, s.ms.mirror, s.ms.present};
                for (std::size_t p = 0; p < sum.size(); ++p) sum[p] += passes[p];
            }
            continue;
        }
        frameMs.push_back(ms + stampMs);
        if (stampMs > 0.0) craterMs.push_back(stampMs);
        captureMs.push_back(s.ms.capture);
        mainMs.push_back(s.ms.main);
        mirrorMs.push_back(s.ms.mirror);
        presentMs.push_back(s.ms.present);
        faces.push_back(s.captureFaces);
        faceTexels.push_back(double(s.captureTexels));
        mirrorReused += s.mirrorReused;
        drawCalls.push_back(s.drawCalls);
        triangles.push_back(double(s.triangles));
    }
    if (const auto errors = gl::takeDebugErrors(); !errors.empty())
        return fail(Error{"GL errors during the benchmark: " + errors.front()});

    nlohmann::ordered_json out;
    // What was asked: enough to run it again.
    out["scene"] = nullptr; // the built-in demo
    if (!command.scene.scenePath.empty()) out["scene"] = command.scene.scenePath;
    out["size"] = fmt::format("{}x{}", command.scene.size.x, command.scene.size.y);
    out["frames"] = command.frames;
    out["orbit"] = asWritten(command.orbitDegPerS);
    out["capture"] = command.capture;
    out["samples"] = command.samples;
    out["normal_map_size"] = fmt::format("{}x{}", renderer.normalMap(0).width(), renderer.normalMap(0).height());
    out["reflections"] = reflectionModeName(session.scene.mirrors[0].reflections);
    out["ball"] = !command.noBall;
    out["objects"] = session.scene.objects.size();

    out["frame_ms_median"] = roundedMs(percentile(frameMs, 0.5));
    out["frame_ms_p95"] = roundedMs(percentile(frameMs, 0.95));
    out["capture_ms"] = roundedMs(percentile(captureMs, 0.5));
    out["main_ms"] = roundedMs(percentile(mainMs, 0.5));
    out["mirror_ms"] = roundedMs(percentile(mirrorMs, 0.5));
    out["present_ms"] = roundedMs(percentile(presentMs, 0.5));
    out["pass_timer"] = queries ? "timer_query" : "glfinish";
    if (command.craters > 0) {
        out["crater_ms"] = roundedMs(percentile(craterMs, 0.5));
        // Whole texels: the median of an even count falls between two craters'.
        out["crater_texels"] = std::llround(percentile(rain.texels(), 0.5));
        out["craters"] = rain.stamped();
    }
    out["capture_faces_per_frame"] = roundedMean(faces);
    out["capture_texels_per_frame"] = roundedMean(faceTexels);
    // The method the capture drew with: one pass per face, the only one left.
    out["capture_method"] = "faces";
    out["mirror_reused_frames"] = mirrorReused;
    out["draw_calls_per_frame"] = roundedMean(drawCalls);
    out["triangles_per_frame"] = roundedMean(triangles);
    // The scene's files read and decoded, then its models' meshes and textures uploaded.
    out["load_ms"] = roundedMs(headless->loadMs + renderer.modelUploadMs());
    out["cube_size"] = renderer.cubeSize(0);
    out["gl_renderer"] = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    // What decided pass_timer: each pass over the warm-up's two frames by each
    // clock. Apart from the figures above, which are the run's.
    const char* const kPassNames[] = {"capture", "main", "mirror", "present"};
    for (std::size_t p = 0; p < fencedMs.size(); ++p) {
        out["diagnostics"]["pass_timer_check"]["fenced_ms"][kPassNames[p]] = fencedMs[p];
        out["diagnostics"]["pass_timer_check"]["queried_ms"][kPassNames[p]] = queriedMs[p];
    }
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
}

} // namespace dimple::cli
