#include "cli/command_line.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace dimple::cli {

namespace {

// Larger than any GL implementation's framebuffer; the GL's own limit is
// checked again once a context exists.
constexpr int kMaxDimension = 16384;

// Where a number was one part of a value (X,Y,Z; WxH), the whole value.
std::string within(std::string_view part, std::string_view whole) {
    return part == whole ? std::string() : fmt::format(" (in '{}')", whole);
}

template <typename T = float> Result<T> parseFloat(std::string_view s, const std::string& whole) {
    T value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
        return Error{fmt::format("'{}' is not a finite number{}", s, within(s, whole))};
    return value;
}

Result<int> parseInt(std::string_view s, const std::string& whole) {
    int value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range && end == s.data() + s.size())
        return Error{fmt::format("'{}' is out of range{}", s, within(s, whole))};
    if (ec != std::errc() || end != s.data() + s.size())
        return Error{fmt::format("'{}' is not a whole number{}", s, within(s, whole))};
    return value;
}

// CLI11 reports option values through exceptions; this turns a Result into one.
template <typename T> T orThrow(Result<T> r, const std::string& option) {
    if (!r) throw CLI::ValidationError(option, r.error().message);
    return std::move(r).value();
}

// An empty value would otherwise read as the option left out: the default
// scene or map loaded, or nothing saved, without a word.
const CLI::Validator kFilePath(
    [](const std::string& s) { return s.empty() ? std::string("an empty path names no file") : std::string(); },
    "PATH");

// CLI11's own integer checks call "1.5" out of range.
CLI::Option* addBoundedInt(CLI::App& app, const std::string& name, int& out, int min, int max,
                           const std::string& help) {
    return app
        .add_option_function<std::string>(
            name,
            [&out, name, min, max](const std::string& s) {
                const int v = orThrow(parseInt(s, s), name);
                if (v < min || v > max)
                    throw CLI::ValidationError(name, fmt::format("{} is out of range [{}..{}]", s, min, max));
                out = v;
            },
            help)
        ->type_name(fmt::format("INT:[{}..{}]", min, max));
}

void addSceneOptions(CLI::App& app, SceneOptions& o, bool camera) {
    app.add_option("--scene", o.scenePath, "Scene file (JSON); the demo scene when left out")->check(kFilePath);
    app.add_option("--normal-map", o.normalMapPath, "Normal map PNG (8 or 16 bit, RGB or RGBA)")->check(kFilePath);
    app.add_option_function<std::string>(
        "--size", [&o](const std::string& s) { o.size = orThrow(parseSize(s), "--size"); },
        "Frame size WxH (1280x720)");
    app.add_option_function<std::string>(
        "--reflections",
        [&o](const std::string& s) {
            if (s == "centre")
                o.reflections = ReflectionMode::Centre;
            else if (s == "corrected")
                o.reflections = ReflectionMode::Corrected;
            else
                throw CLI::ValidationError("--reflections", fmt::format("'{}' is neither 'centre' nor 'corrected'", s));
        },
        "centre | corrected (default)");
    if (!camera) return;
    app.add_option_function<std::string>(
        "--camera-position",
        [&o](const std::string& s) { o.cameraPosition = orThrow(parseVec3(s), "--camera-position"); },
        "Camera position X,Y,Z (overrides the scene's)");
    app.add_option_function<std::string>(
        "--camera-target", [&o](const std::string& s) { o.cameraTarget = orThrow(parseVec3(s), "--camera-target"); },
        "Camera target X,Y,Z (overrides the scene's)");
}

struct FloatRange {
    float min, max;
    bool minAllowed; // false: min itself is out of range
};

// CLI11's own number checks take NaN for in range, and a double that
// overflows the float it is stored in.
template <typename T>
void addBoundedFloat(CLI::App& app, const std::string& name, T& out, FloatRange range, const std::string& help) {
    app.add_option_function<std::string>(
        name,
        [&out, name, range](const std::string& s) {
            const T v = orThrow(parseFloat<T>(s, s), name);
            if (v > range.max || v < range.min || (v == range.min && !range.minAllowed))
                throw CLI::ValidationError(name, fmt::format("{} is out of range {}{}..{}]", s,
                                                             range.minAllowed ? "[" : "(", range.min, range.max));
            out = v;
        },
        help);
}

constexpr FloatRange kCraterMetres{0.0f, 1000.0f, false};

void addCraterOptions(CLI::App& app, CraterOptions& o) {
    app.add_option_function<std::vector<std::string>>(
           "--crater",
           [&o](const std::vector<std::string>& list) {
               for (const std::string& s : list) {
                   const glm::vec3 d = orThrow(parseVec3(s), "--crater");
                   if (glm::dot(d, d) == 0.0f) throw CLI::ValidationError("--crater", "direction must not be zero");
                   o.directions.push_back(d);
               }
           },
           "Crater direction X,Y,Z from the ball's centre (repeatable)")
        ->take_all();
    app.add_option_function<std::vector<std::string>>(
           "--shoot-at",
           [&o](const std::vector<std::string>& list) {
               for (const std::string& s : list) o.shootAt.push_back(orThrow(parseVec3(s), "--shoot-at"));
           },
           "Fire a projectile at time 0 toward world point X,Y,Z (repeatable)")
        ->take_all();
    addBoundedFloat(app, "--gravity", o.gravity, {0.0f, 1000.0f, true}, "Projectile gravity in m/s^2, down (9.81)");
    addBoundedFloat(app, "--projectile-speed", o.projectileSpeed, {0.0f, 100000.0f, false},
                    "Projectile muzzle speed in m/s (20)");
    addBoundedFloat(app, "--crater-radius", o.radius, kCraterMetres, "Crater radius in metres");
    addBoundedFloat(app, "--crater-depth", o.depth, kCraterMetres, "Crater depth in metres");
    app.add_option("--save-normal-map", o.saveNormalMapPath, "Write the dented normal map here (16-bit PNG)")
        ->check(kFilePath);
}

void addCubeSizeOption(CLI::App& app, int& cubeSize) {
    app.add_option_function<std::string>(
        "--cube-size",
        [&cubeSize](const std::string& s) {
            if (s == "auto") {
                cubeSize = 0;
                return;
            }
            const int n = orThrow(parseInt(s, s), "--cube-size");
            if (n < 8 || n > kMaxDimension)
                throw CLI::ValidationError("--cube-size", fmt::format("{} is out of range (8..{})", n, kMaxDimension));
            cubeSize = n;
        },
        "Environment cube face size, or auto (default: from the mirror's size on screen)");
}

void addViewOption(CLI::App& app, render::MirrorView& view) {
    app.add_option_function<std::string>(
        "--view",
        [&view](const std::string& s) {
            if (s == "shaded")
                view = render::MirrorView::Shaded;
            else if (s == "normals")
                view = render::MirrorView::Normals;
            else
                throw CLI::ValidationError("--view", fmt::format("'{}' is neither 'shaded' nor 'normals'", s));
        },
        "shaded | normals (the mirror's shading normals, n * 0.5 + 0.5, on black)");
}

} // namespace

Result<glm::ivec2> parseSize(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return Error{fmt::format("'{}' is not a size WxH", text)};
    const auto w = parseInt(std::string_view(text).substr(0, x), text);
    const auto h = parseInt(std::string_view(text).substr(x + 1), text);
    if (!w) return w.error();
    if (!h) return h.error();
    if (*w <= 0 || *h <= 0 || *w > kMaxDimension || *h > kMaxDimension)
        return Error{fmt::format("size {} is out of range (1..{} on a side)", text, kMaxDimension)};
    return glm::ivec2(*w, *h);
}

Result<glm::vec3> parseVec3(const std::string& text) {
    glm::vec3 v{0.0f};
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
        const auto comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos))
            return Error{fmt::format("'{}' is not three numbers X,Y,Z", text)};
        const auto value = parseFloat(rest.substr(0, comma), text);
        if (!value) return value.error();
        v[i] = *value;
        rest = i < 2 ? rest.substr(comma + 1) : std::string_view{};
    }
    return v;
}

Result<Command> parseCommandLine(const std::vector<std::string>& args) {
    CLI::App app{"dimple: a mirror ball in a live scene that you can dent", "dimple"};
    app.set_help_all_flag("--help-all", "Help for every command");
    WindowCommand window;
    RenderCommand render;
    BenchCommand bench;

    addSceneOptions(app, window.scene, false);
    addCraterOptions(app, window.craters);
    addBoundedInt(app, "--fps-cap", window.fpsCap, 0, 10000, "Frame rate cap (0: uncapped)");
    addBoundedInt(app, "--frames", window.frames, 1, std::numeric_limits<int>::max(), "Quit after N frames");
    app.add_option("--screenshot", window.screenshotPath, "Write the last frame to this PNG on exit")->check(kFilePath);
    addCubeSizeOption(app, window.cubeSize);
    addViewOption(app, window.view);

    CLI::App* renderCmd = app.add_subcommand("render", "Render one frame headless to a PNG");
    addSceneOptions(*renderCmd, render.scene, true);
    addCraterOptions(*renderCmd, render.craters);
    renderCmd->add_option("--out", render.outPath, "Output PNG")->required()->check(kFilePath);
    addBoundedFloat(*renderCmd, "--time", render.timeS, {0.0f, 1.0e6f, true}, "Simulate to this time in seconds");
    addCubeSizeOption(*renderCmd, render.cubeSize);
    addViewOption(*renderCmd, render.view);

    CLI::App* benchCmd = app.add_subcommand("bench", "Render frames headless and print timings as JSON");
    addSceneOptions(*benchCmd, bench.scene, true);
    addBoundedInt(*benchCmd, "--frames", bench.frames, 1, 1000000, "Frames to render");
    addCubeSizeOption(*benchCmd, bench.cubeSize);
    benchCmd->add_flag("--no-ball", bench.noBall, "The same scene without the ball and its capture");
    addBoundedInt(*benchCmd, "--craters", bench.craters, 0, 1000000, "Stamp N craters across the run");
    addBoundedFloat(*benchCmd, "--crater-radius", bench.craterRadius, kCraterMetres,
                    "Radius of those craters in metres (0.15)");
    addBoundedInt(*benchCmd, "--normal-map-size", bench.normalMapWidth, 4, kMaxDimension, "A flat normal map this wide")
        ->excludes("--normal-map");
    benchCmd->add_option_function<std::string>(
        "--capture",
        [&bench](const std::string& s) {
            if (s == "auto") {
                bench.capture.reset();
                return;
            }
            for (CaptureMethod m : {CaptureMethod::Faces, CaptureMethod::Layered})
                if (s == captureMethodName(m)) {
                    bench.capture = m;
                    return;
                }
            throw CLI::ValidationError("--capture", fmt::format("'{}' is not faces, layered or auto", s));
        },
        "faces (a pass per cube face), layered (one pass, gl_Layer) or auto (default: the faster, timed)");
    addBoundedFloat(*benchCmd, "--orbit", bench.orbitDegPerS, {-36000.0f, 36000.0f, true},
                    "Circle the camera about its target's vertical at this many degrees per second (0)");

    app.require_subcommand(0, 1);
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        return Command{HelpText{app.help()}};
    } catch (const CLI::CallForAllHelp&) {
        return Command{HelpText{app.help("", CLI::AppFormatMode::All)}};
    } catch (const CLI::ExtrasError&) {
        // CLI11's own message lists them last first.
        std::string extras;
        for (const std::string& a : app.remaining(true)) extras += (extras.empty() ? "" : " ") + a;
        return Error{"not expected: " + extras + " (an unknown option, or a value no option takes)"};
    } catch (const CLI::ParseError& e) {
        return Error{e.what()};
    }
    if (renderCmd->parsed()) return Command{render};
    if (benchCmd->parsed()) {
        // Craters on a ball that is not there would time work no frame shows.
        if (bench.noBall && bench.craters > 0) return Error{"--craters: there is no ball to dent with --no-ball"};
        return Command{bench};
    }
    window.sizeGiven = app.count("--size") > 0;
    window.craterRadiusGiven = app.count("--crater-radius") > 0;
    window.craterDepthGiven = app.count("--crater-depth") > 0;
    return Command{window};
}

} // namespace dimple::cli
