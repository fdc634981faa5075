#pragma once
// What the *_clitest.cpp files share: running the built `dimple` (its path is
// the DIMPLE_BIN macro, set by tests/CMakeLists.txt) and reading back the
// pictures it writes.

#include "scene/png_image.h"
#include "support/child_process.h"
#include "support/image_compare.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace dimple::test {

// Without these the bare command would open a window on the developer's
// screen; the window tests get theirs from xvfb-run, which sets DISPLAY itself.
inline const std::vector<std::string> kDisplayVariables = {"DISPLAY", "WAYLAND_DISPLAY"};

inline ProcessResult runDimple(const std::vector<std::string>& args, const std::string& workingDir = {}) {
    std::vector<std::string> argv = {DIMPLE_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProcess(argv, {workingDir, kDisplayVariables});
}

// Runs dimple on a fresh Xvfb, in workingDir, with its settings in
// workingDir/config and its autosaves in workingDir/state (the developer's
// own would change what shows, and must not be touched), HOME at
// workingDir/home, DIMPLE_TEST_EVENTS set to `events`, and then `env`
// ("NAME=value", overriding those). -a picks a free display number and, on
// Debian's xvfb-run, tries the next one when another Xvfb takes it first, so
// parallel tests do not collide.
inline std::vector<std::string> onXvfb(const std::string& workingDir, const std::string& events,
                                       const std::vector<std::string>& env = {}) {
    std::vector<std::string> argv = {"env",
                                     "XDG_CONFIG_HOME=" + workingDir + "/config",
                                     "XDG_STATE_HOME=" + workingDir + "/state",
                                     "HOME=" + workingDir + "/home",
                                     "DIMPLE_TEST_EVENTS=" + events,
                                     "DIMPLE=" DIMPLE_BIN};
    argv.insert(argv.end(), env.begin(), env.end());
    argv.insert(argv.end(), {"xvfb-run", "-a", "-s", "-screen 0 1280x800x24"});
    return argv;
}
// Runs `command` under xvfb-run, reporting the command's own exit status.
// xvfb-run replaces a status with 5 when removing its temporary folder fails
// after the command has finished (seen once on a loaded CI machine), so the
// command writes its status to a file of its own, and xvfb-run's line about
// its folder is dropped from err.
inline ProcessResult underXvfb(const std::string& workingDir, const std::string& events,
                               const std::vector<std::string>& env, const std::vector<std::string>& command) {
    const TempDir statusDir;
    const std::string statusFile = statusDir.file("status");
    std::vector<std::string> argv = onXvfb(workingDir, events, env);
    argv.insert(argv.end(), {"sh", "-c", "\"$@\"; s=$?; echo $s >\"" + statusFile + "\"; exit $s", "sh"});
    argv.insert(argv.end(), command.begin(), command.end());
    ProcessResult result = runProcess(argv, {workingDir, kDisplayVariables});
    std::ifstream status(statusFile);
    if (int own = 0; status >> own && own != result.status) {
        result.status = own;
        std::string kept;
        for (const std::string& line : result.errLines()) {
            const bool aboutItsFolder = line.starts_with("xvfb-run: error: problem while cleaning up") ||
                                        (line.starts_with("rm: ") && line.find("xvfb-run.") != std::string::npos);
            if (!aboutItsFolder) kept += line + "\n";
        }
        result.err = kept;
    }
    return result;
}
inline ProcessResult runInWindow(const std::vector<std::string>& args, const std::string& workingDir,
                                 const std::string& events = {}, const std::vector<std::string>& env = {}) {
    std::vector<std::string> command = {DIMPLE_BIN};
    command.insert(command.end(), args.begin(), args.end());
    return underXvfb(workingDir, events, env, command);
}
// The same display for a bash script that starts "$DIMPLE" itself, for what
// one process cannot do alone: read the window's stdout while it runs, or
// click it with xdotool.
inline ProcessResult runScriptOnXvfb(const std::string& script, const std::string& workingDir,
                                     const std::string& events = {}) {
    return underXvfb(workingDir, events, {}, {"bash", "-c", script});
}
// The autosaves runInWindow's dimple keeps, sorted: full paths of the
// *.autosave.png files in workingDir/state/dimple.
inline std::vector<std::string> autosavesIn(const std::string& workingDir) {
    std::vector<std::string> found;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(workingDir + "/state/dimple", ec))
        if (entry.path().string().ends_with(".autosave.png")) found.push_back(entry.path().string());
    std::sort(found.begin(), found.end());
    return found;
}
inline constexpr const char* kNoXvfb = "xvfb-run is not installed: scripts/setup installs it (scripts/deps.txt)";

// An 8-bit RGB PNG as dimple writes them; empty (width 0) after a test failure
// when the file is missing or not such a PNG.
inline RgbImage readRgbPng(const std::string& path) {
    const Result<Image16> png = readPng(path);
    if (!png) {
        ADD_FAILURE() << png.error().message;
        return {};
    }
    if (png->channels != 3 || png->sourceBitDepth != 8) {
        ADD_FAILURE() << path << ": expected 8-bit RGB, got " << png->channels << " channels at " << png->sourceBitDepth
                      << " bits";
        return {};
    }
    RgbImage image{png->width, png->height, {}};
    image.rgb.reserve(png->pixels.size());
    for (std::uint16_t v : png->pixels) image.rgb.push_back(std::uint8_t(v / 257));
    return image;
}

// The way every usage error and bad input must end: status 2, one line on
// stderr that says it is dimple's error, nothing on stdout.
inline void expectUsageError(const ProcessResult& r) {
    EXPECT_EQ(r.status, 2) << r.err;
    const std::vector<std::string> lines = r.errLines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_TRUE(lines[0].starts_with("dimple: error: ")) << lines[0];
    EXPECT_EQ(r.out, "");
}

// The middle of a 320x200 frame, where the tests put the mirror's dent, less
// the window's crosshair: how many pixels of `a` are within 8 levels of `b`
// (real time moves the window's orbiting objects a little), and how many
// equal `plain` exactly, when given.
struct MiddleAgreement {
    int compared = 0, agree = 0, likePlain = 0;
};
inline MiddleAgreement compareMiddle(const RgbImage& a, const RgbImage& b, const RgbImage* plain = nullptr) {
    MiddleAgreement m;
    for (int y = 90; y < 110; ++y) {
        for (int x = 150; x < 170; ++x) {
            if ((x >= 157 && x < 163) || (y >= 97 && y < 103)) continue; // the crosshair
            ++m.compared;
            m.agree +=
                glm::all(glm::lessThanEqual(glm::abs(glm::ivec3(a.at(x, y)) - glm::ivec3(b.at(x, y))), glm::ivec3(8)));
            if (plain) m.likePlain += a.at(x, y) == plain->at(x, y);
        }
    }
    return m;
}

} // namespace dimple::test
