// The command line as a person reads it: every option's help says its
// default, misspelt options and commands get a suggestion, and an option
// given to the wrong command names the commands it belongs to.

#include "cli/command_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>

namespace dimple::cli {
namespace {

struct HelpEntry {
    std::string command; // "" for the window
    std::string option;  // "--size"
    std::string text;    // the rest of its entry, which may wrap onto the next line
};

// The entries of `--help-all`: the window's options, then each command's.
std::vector<HelpEntry> helpEntries() {
    const Result<Command> help = parseCommandLine({"--help-all"});
    EXPECT_TRUE(help.ok() && std::holds_alternative<HelpText>(*help));
    std::istringstream lines(help.ok() ? std::get<HelpText>(*help).text : "");
    std::vector<HelpEntry> entries;
    std::string command, line;
    while (std::getline(lines, line)) {
        const auto start = line.find_first_not_of(' ');
        if (start == std::string::npos) continue;
        if (start == 0 && (line == "render" || line == "bench")) command = line;
        if (line[start] == '-') {
            const auto end = line.find(' ', start);
            std::string name = line.substr(start, end - start);
            name = name.substr(name.rfind(',') + 1); // "-h,--help"
            entries.push_back({command, name, end == std::string::npos ? "" : line.substr(end)});
        } else if (start > 8 && !entries.empty()) {
            entries.back().text += line;
        }
    }
    return entries;
}

std::optional<std::string> shownDefault(const HelpEntry& e) {
    static const std::regex kDefault(R"(\(default: (.*)\)$)");
    std::smatch m;
    if (!std::regex_search(e.text, m, kDefault)) return std::nullopt;
    return m[1].str();
}

TEST(CommandLine, EveryOptionShowsItsDefault) {
    const std::vector<HelpEntry> entries = helpEntries();
    EXPECT_GT(entries.size(), 40u); // all three commands were read
    for (const HelpEntry& e : entries) {
        // Flags that print and exit, and an option that must be given, have none.
        if (e.option == "--help" || e.option == "--help-all" || e.option == "--version" ||
            e.text.find("REQUIRED") != std::string::npos)
            continue;
        EXPECT_TRUE(shownDefault(e).has_value()) << e.command << " " << e.option << ":" << e.text;
    }
}

std::vector<std::string> baseArgs(const std::string& command) {
    if (command == "render") return {"render", "--out", "x.png"};
    if (command.empty()) return {};
    return {command};
}

// What the *Given flags record is that the option was on the line, which here it was.
Command withoutGivenFlags(Command c) {
    if (auto* w = std::get_if<WindowCommand>(&c))
        w->sizeGiven = w->craterRadiusGiven = w->craterDepthGiven = w->jpegQualityGiven = false;
    if (auto* r = std::get_if<RenderCommand>(&c)) r->jpegQualityGiven = r->framesGiven = false;
    return c;
}

// A default shown as a value must be the one the command takes when the
// option is left out: giving it changes nothing.
TEST(CommandLine, AShownDefaultGivenExplicitlyChangesNothing) {
    // Defaults said in words ("the scene's", "none", "until closed"), and a flag.
    const std::vector<std::string> describedInWords = {
        "--scene", "--normal-map", "--reflections", "--camera-position", "--camera-target", "--crater", "--shoot-at",
        "--save-normal-map", "--screenshot", "--normal-map-size", "--no-ball", "--quality", "window --size",
        "window --crater-radius", "window --crater-depth", "window --frames", "--camera-index", "--quiet",
        // render's clip options: each needs --frames beside it.
        "--fps", "--crf", "--video-codec", "--mirror-mesh", "--save-gltf"};
    int checked = 0;
    for (const HelpEntry& e : helpEntries()) {
        const auto value = shownDefault(e);
        if (!value || e.text.find("REQUIRED") != std::string::npos) continue; // --out has no default to give
        SCOPED_TRACE((e.command.empty() ? "window" : e.command) + " " + e.option + " " + *value);
        const Result<Command> left = parseCommandLine(baseArgs(e.command));
        ASSERT_TRUE(left.ok()) << left.error().message;
        std::vector<std::string> args = baseArgs(e.command);
        args.insert(args.end(), {e.option, *value});
        const Result<Command> given = parseCommandLine(args);
        const std::string key = (e.command.empty() ? "window " : "") + e.option;
        const bool inWords =
            std::find(describedInWords.begin(), describedInWords.end(), key) != describedInWords.end() ||
            std::find(describedInWords.begin(), describedInWords.end(), e.option) != describedInWords.end();
        if (inWords) continue;
        ASSERT_TRUE(given.ok()) << given.error().message;
        EXPECT_TRUE(withoutGivenFlags(*given) == withoutGivenFlags(*left));
        ++checked;
    }
    EXPECT_GE(checked, 15); // the numbers, sizes and modes of all three commands
}

std::string errorOf(const std::vector<std::string>& args) {
    const Result<Command> r = parseCommandLine(args);
    EXPECT_FALSE(r.ok());
    return r.ok() ? "" : r.error().message;
}

TEST(CommandLine, AnOptionOfAnotherCommandSaysWhoseItIs) {
    EXPECT_EQ(errorOf({"render", "--orbit", "30", "--out", "x.png"}), "--orbit is an option of bench, not render");
    EXPECT_EQ(errorOf({"render", "--fps-cap", "30", "--out", "x.png"}),
              "--fps-cap is an option of the window, not render");
    EXPECT_EQ(errorOf({"--out", "x.png"}), "--out is an option of render, not the window");
    EXPECT_EQ(errorOf({"bench", "--screenshot=x.png"}), "--screenshot is an option of the window, not bench");
    EXPECT_EQ(errorOf({"bench", "--crater", "1,0,0"}), "--crater is an option of the window and render, not bench");
    // Before the command, the window takes it, and the command would run without it.
    EXPECT_EQ(errorOf({"--fps-cap", "3", "render", "--out", "x.png"}),
              "--fps-cap is an option of the window, not render");
    EXPECT_EQ(errorOf({"--size", "8x8", "render", "--out", "x.png"}),
              "--size goes after render: before it, it is the window's");
}

TEST(CommandLine, MisspeltOptionsAndCommandsGetASuggestion) {
    EXPECT_EQ(errorOf({"--framez", "3"}), "not expected: --framez 3 (did you mean --frames?)");
    EXPECT_EQ(errorOf({"render", "--out", "x.png", "--crater-raduis", "0.1"}),
              "not expected: --crater-raduis 0.1 (did you mean --crater-radius?)");
    EXPECT_EQ(errorOf({"bench", "--orbitt=2"}), "not expected: --orbitt=2 (did you mean --orbit?)");
    EXPECT_EQ(errorOf({"rendr", "--out", "x.png"}), "not expected: rendr --out x.png (did you mean render?)");
    EXPECT_EQ(errorOf({"bnech", "--framez", "3"}),
              "not expected: bnech --framez 3 (did you mean bench for bnech, --frames for --framez?)");
}

TEST(CommandLine, NothingNearGetsNoSuggestion) {
    EXPECT_EQ(errorOf({"--no-such-flag"}),
              "not expected: --no-such-flag (an unknown option, or a value no option takes)");
    EXPECT_EQ(errorOf({"render", "--out", "x.png", "extra"}),
              "not expected: extra (an unknown option, or a value no option takes)");
}

TEST(CommandLine, ReflectionsTakeBothSpellingsOfCentre) {
    for (const char* spelling : {"centre", "center"}) {
        SCOPED_TRACE(spelling);
        const Result<Command> r = parseCommandLine({"render", "--out", "x.png", "--reflections", spelling});
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(std::get<RenderCommand>(*r).scene.reflections, ReflectionMode::Centre);
    }
}

} // namespace
} // namespace dimple::cli
