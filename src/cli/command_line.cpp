#include "cli/command_line.h"

#include "app/screenshot.h"
#include "cli/option_values.h"
#include "cli/unexpected_arguments.h"
#include "cli/version.h"
#include "core/sample_pattern.h"
#include "scene/jpeg_image.h"
#include "scene/scene_json.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <limits>

namespace dimple::cli {

namespace {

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

// Every option's help ends with its default: what happens when it is left out.
std::string withDefault(const std::string& help, std::string_view value) {
    return fmt::format("{} (default: {})", help, value);
}

// The window's options are the top level's.
bool isWindow(const CLI::App& app) { return app.get_parent() == nullptr; }

// CLI11's own integer checks call "1.5" out of range. The default shown is
// out's value unless `defaultText` says it in words.
CLI::Option* addBoundedInt(CLI::App& app, const std::string& name, int& out, int min, int max, const std::string& help,
                           std::string_view defaultText = {}) {
    const std::string shown = defaultText.empty() ? fmt::format("{}", out) : std::string(defaultText);
    return app
        .add_option_function<std::string>(
            name,
            [&out, name, min, max](const std::string& s) {
                const int v = orThrow(parseInt(s, s), name);
                if (v < min || v > max)
                    throw CLI::ValidationError(name, fmt::format("{} is out of range [{}..{}]", s, min, max));
                out = v;
            },
            withDefault(help, shown))
        ->type_name(fmt::format("INT:[{}..{}]", min, max));
}

void addSceneOptions(CLI::App& app, SceneOptions& o, bool camera) {
    app.add_option("--scene", o.scenePath,
                   withDefault("Scene file (JSON), or a glTF 2.0 file (.glb, .gltf) as the whole world",
                               "the built-in demo scene"))
        ->check(kFilePath);
    app.add_option("--normal-map", o.normalMapPath,
                   withDefault("Normal map PNG (8 or 16 bit, RGB or RGBA)", "the scene's ball.normal_map, else flat"))
        ->check(kFilePath);
    app.add_option(
           "--mirror-mesh", o.mirrorMesh,
           withDefault("A glTF file's mesh as the mirror, FILE or FILE:NODE (a node's name)", "the scene's ball"))
        ->type_name("FILE[:NODE]");
    const std::string size = fmt::format("{}x{}", o.size.x, o.size.y);
    app.add_option_function<std::string>(
        "--size", [&o](const std::string& s) { o.size = orThrow(parseSize(s), "--size"); },
        withDefault("Frame size WxH", isWindow(app) ? "the window's last size, else " + size : size));
    app.add_option_function<std::string>(
        "--reflections",
        [&o](const std::string& s) {
            o.reflections = reflectionModeNamed(s);
            if (!o.reflections)
                throw CLI::ValidationError("--reflections",
                                           fmt::format("'{}' is neither 'centre' (or 'center') nor 'corrected'", s));
        },
        withDefault("centre (or center) | corrected", "the scene's ball.reflections, else corrected"));
    if (!camera) return;
    app.add_option_function<std::string>(
        "--camera-position",
        [&o](const std::string& s) { o.cameraPosition = orThrow(parseVec3(s), "--camera-position"); },
        withDefault("Camera position X,Y,Z", "the scene's"));
    app.add_option_function<std::string>(
        "--camera-target", [&o](const std::string& s) { o.cameraTarget = orThrow(parseVec3(s), "--camera-target"); },
        withDefault("Camera target X,Y,Z", "the scene's"));
    addBoundedInt(app, "--camera-index", o.cameraIndex, 0, std::numeric_limits<int>::max(),
                  "Which of a glTF --scene's perspective cameras to view from, counted from 0",
                  "the file's first, else framed on the model");
}

struct FloatRange {
    float min, max;
    bool minAllowed; // false: min itself is out of range
};

// CLI11's own number checks take NaN for in range, and a double that
// overflows the float it is stored in.
template <typename T>
void addBoundedFloat(CLI::App& app, const std::string& name, T& out, FloatRange range, const std::string& help,
                     std::string_view defaultText = {}) {
    const std::string shown = defaultText.empty() ? fmt::format("{}", out) : std::string(defaultText);
    app.add_option_function<std::string>(
        name,
        [&out, name, range](const std::string& s) {
            const T v = orThrow(parseFloat<T>(s, s), name);
            if (v > range.max || v < range.min || (v == range.min && !range.minAllowed))
                throw CLI::ValidationError(name, fmt::format("{} is out of range {}{}..{}]", s,
                                                             range.minAllowed ? "[" : "(", range.min, range.max));
            out = v;
        },
        withDefault(help, shown));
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
           withDefault("Crater direction X,Y,Z from the ball's centre (repeatable)", "none"))
        ->take_all();
    app.add_option_function<std::vector<std::string>>(
           "--shoot-at",
           [&o](const std::vector<std::string>& list) {
               for (const std::string& s : list) o.shootAt.push_back(orThrow(parseVec3(s), "--shoot-at"));
           },
           withDefault("Fire a projectile at time 0 toward world point X,Y,Z (repeatable)", "none"))
        ->take_all();
    addBoundedFloat(app, "--gravity", o.gravity, {0.0f, 1000.0f, true}, "Projectile gravity in m/s^2, down");
    addBoundedFloat(app, "--projectile-speed", o.projectileSpeed, {0.0f, 100000.0f, false},
                    "Projectile muzzle speed in m/s");
    // The window remembers the crater size +/- last chose.
    const auto remembered = [&app](float metres) {
        return isWindow(app) ? fmt::format("the window's last, else {}", metres) : std::string();
    };
    addBoundedFloat(app, "--crater-radius", o.radius, kCraterMetres, "Crater radius in metres", remembered(o.radius));
    addBoundedFloat(app, "--crater-depth", o.depth, kCraterMetres, "Crater depth in metres", remembered(o.depth));
    app.add_option("--save-normal-map", o.saveNormalMapPath,
                   withDefault("Write the dented normal map here (16-bit PNG)", "none"))
        ->check(kFilePath);
    app.add_option("--save-gltf", o.saveGltfPath,
                   withDefault("Write the mirror, dented, as a glTF binary (.glb) here", "none"))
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
        withDefault("Environment cube face size, or auto: from the mirror's size on screen",
                    cubeSize == 0 ? std::string("auto") : fmt::format("{}", cubeSize)));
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
        withDefault("shaded | normals (the mirror's shading normals, n * 0.5 + 0.5, on black)",
                    view == render::MirrorView::Shaded ? "shaded" : "normals"));
}

void addSamplesOption(CLI::App& command, int& samples) {
    command
        .add_option_function<std::string>(
            "--samples",
            [&samples](const std::string& s) {
                const int n = orThrow(parseInt(s, s), "--samples");
                if (!isSampleCount(n))
                    throw CLI::ValidationError("--samples", fmt::format("{} is not 1, 2, 4, 8 or 16", s));
                samples = n;
            },
            withDefault("Supersample each frame with N samples per pixel: 1 (off), 2, 4, 8 or 16",
                        fmt::format("{}", samples)))
        ->type_name("N");
}

// --out's and --screenshot's, for a .jpg or .jpeg.
void addQualityOption(CLI::App& command, int& quality) {
    addBoundedInt(command, "--quality", quality, kMinJpegQuality, kMaxJpegQuality, "JPEG quality",
                  fmt::format("{} for a .jpg or .jpeg", app::kDefaultJpegQuality));
}

} // namespace

Result<Command> parseCommandLine(const std::vector<std::string>& args) {
    CLI::App app{"dimple: a mirror ball in a live scene that you can dent", "dimple"};
    app.set_help_all_flag("--help-all", "Help for every command");
    app.set_version_flag("--version", fmt::format("dimple {}", versionText()), "Print the version and exit");
    WindowCommand window;
    RenderCommand render;
    BenchCommand bench;

    addSceneOptions(app, window.scene, true);
    addCraterOptions(app, window.craters);
    addBoundedInt(app, "--fps-cap", window.fpsCap, 0, 10000, "Frame rate cap (0: uncapped)");
    addBoundedInt(app, "--frames", window.frames, 1, std::numeric_limits<int>::max(), "Quit after N frames",
                  "until closed");
    app.add_option("--screenshot", window.screenshotPath,
                   withDefault("Write the last frame to this .png or .jpg on exit", "none"))
        ->check(kFilePath);
    addQualityOption(app, window.jpegQuality);
    addCubeSizeOption(app, window.cubeSize);
    addViewOption(app, window.view);

    CLI::App* renderCmd = app.add_subcommand("render", "Render one frame headless to a PNG or JPEG");
    addSceneOptions(*renderCmd, render.scene, true);
    addCraterOptions(*renderCmd, render.craters);
    renderCmd
        ->add_option("--out", render.outPath,
                     "Output .png or .jpg, or - for PNG on standard output; with --frames also a numbered "
                     "frame-%04d.png, or a clip.mp4, clip.webm or clip.gif")
        ->required()
        ->check(kFilePath);
    addQualityOption(*renderCmd, render.jpegQuality);
    addBoundedFloat(*renderCmd, "--time", render.timeS, {0.0f, 1.0e6f, true},
                    "Simulate to this time in seconds (a clip's first frame)");
    addCubeSizeOption(*renderCmd, render.cubeSize);
    addViewOption(*renderCmd, render.view);
    addBoundedInt(*renderCmd, "--frames", render.frames, 1, 1000000,
                  "Render N frames, --fps apart, in one run; given (even as 1), --out may name a picture "
                  "sequence or a clip");
    CLI::Option* frames = renderCmd->get_option("--frames");
    addBoundedFloat(*renderCmd, "--fps", render.fps, {0.0f, 1000.0f, false}, "Frames per second of --frames");
    renderCmd->get_option("--fps")->needs(frames);
    addBoundedInt(*renderCmd, "--crf", render.crf, 0, 63,
                  "A clip's constant quality, lower is better: libx264/libx265 0..51, libvpx/libaom 0..63",
                  "23 for libx264, 28 libx265, 31 libvpx-vp9, 30 libaom-av1, 10 libvpx")
        ->needs(frames);
    renderCmd
        ->add_option("--video-codec", render.videoCodec,
                     withDefault("FFmpeg encoder for a clip: libx264, libx265, libaom-av1 (.mp4); libvpx-vp9, "
                                 "libvpx, libaom-av1 (.webm)",
                                 "libx264 for .mp4, libvpx-vp9 for .webm"))
        ->needs(frames);
    addBoundedFloat(*renderCmd, "--camera-orbit", render.cameraOrbitDegPerS, {-36000.0f, 36000.0f, true},
                    "Turn the camera about its target's vertical at this many degrees per second");
    renderCmd->add_flag("--quiet", render.quiet,
                        withDefault("No progress line on a terminal while --frames renders", "off"));
    addSamplesOption(*renderCmd, render.samples);

    CLI::App* benchCmd = app.add_subcommand("bench", "Render frames headless and print timings as JSON");
    addSceneOptions(*benchCmd, bench.scene, true);
    addBoundedInt(*benchCmd, "--frames", bench.frames, 1, 1000000, "Frames to render");
    addCubeSizeOption(*benchCmd, bench.cubeSize);
    benchCmd->add_flag("--no-ball", bench.noBall,
                       withDefault("The same scene without the ball and its capture", bench.noBall ? "on" : "off"));
    addBoundedInt(*benchCmd, "--craters", bench.craters, 0, 1000000, "Stamp N craters across the run");
    addBoundedFloat(*benchCmd, "--crater-radius", bench.craterRadius, kCraterMetres,
                    "Radius of those craters in metres");
    addBoundedInt(*benchCmd, "--normal-map-size", bench.normalMapWidth, 4, kMaxDimension, "A flat normal map this wide",
                  "the scene's map")
        ->excludes("--normal-map");
    benchCmd->add_option_function<std::string>(
        "--capture",
        [&bench](const std::string& s) {
            // Refused, not quietly run as faces: a script comparing the two
            // would measure one twice and learn nothing.
            if (s == "layered")
                throw CLI::ValidationError("--capture", "the layered capture was removed, being slower than one pass "
                                                        "per face (README, Performance): use faces");
            if (s != "faces" && s != "auto")
                throw CLI::ValidationError("--capture", fmt::format("'{}' is not faces or auto", s));
            bench.capture = s;
        },
        withDefault("faces (a pass per cube face), or auto, the same", bench.capture));
    addBoundedFloat(*benchCmd, "--orbit", bench.orbitDegPerS, {-36000.0f, 36000.0f, true},
                    "Circle the camera about its target's vertical at this many degrees per second");
    addSamplesOption(*benchCmd, bench.samples);

    app.require_subcommand(0, 1);
    const CLI::App* const commands[] = {&app, renderCmd, benchCmd};
    const auto active = [&]() -> const CLI::App& {
        return renderCmd->parsed() ? *renderCmd : benchCmd->parsed() ? *benchCmd : app;
    };
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        return Command{HelpText{app.help()}};
    } catch (const CLI::CallForAllHelp&) {
        return Command{HelpText{app.help("", CLI::AppFormatMode::All)}};
    } catch (const CLI::CallForVersion& e) {
        return Command{HelpText{std::string(e.what()) + "\n"}};
    } catch (const CLI::ExtrasError&) {
        // CLI11's own message lists them last first.
        return Error{explainUnexpected(commands, active(), app.remaining(true), args.front())};
    } catch (const CLI::ParseError& e) {
        return Error{e.what()};
    }
    if (const auto misplaced = optionBeforeCommand(commands, active())) return Error{*misplaced};
    render.jpegQualityGiven = renderCmd->count("--quality") > 0;
    render.framesGiven = renderCmd->count("--frames") > 0;
    if (renderCmd->parsed()) return Command{render};
    if (benchCmd->parsed()) {
        // Craters on a ball that is not there would time work no frame shows.
        if (bench.noBall && bench.craters > 0) return Error{"--craters: there is no ball to dent with --no-ball"};
        return Command{bench};
    }
    window.sizeGiven = app.count("--size") > 0;
    window.craterRadiusGiven = app.count("--crater-radius") > 0;
    window.craterDepthGiven = app.count("--crater-depth") > 0;
    window.jpegQualityGiven = app.count("--quality") > 0;
    return Command{window};
}

} // namespace dimple::cli
