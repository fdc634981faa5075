// The window never replaces a file it did not load or write without asking,
// keeps the previous version when it does, offers to load the map an
// earlier session left, and deals with autosaves that are not this map's:
// each case driven through the window (DIMPLE_TEST_EVENTS), each checked
// by the bytes left on disk.

#include "cli/cli_fixture.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <filesystem>
#include <fstream>

namespace dimple::test {
namespace {

class SaveGuard : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(onPath("xvfb-run")) << kNoXvfb; }

    ProcessResult run(const std::vector<std::string>& args, const std::string& events = {},
                      const std::vector<std::string>& env = {}) {
        std::vector<std::string> argv = {"--frames", "6",       "--screenshot",    shot,
                                         "--size",   "320x200", "--crater-radius", "0.4"};
        argv.insert(argv.end(), args.begin(), args.end());
        return runInWindow(argv, dir.path(), events, env);
    }
    bool exists(const std::string& name) const { return std::filesystem::exists(dir.file(name)); }
    std::vector<std::uint8_t> bytes(const std::string& name) const { return readFileBytes(dir.file(name)); }

    // Session 1 of the issue: a crater, Ctrl+S; returns the map's bytes.
    std::vector<std::uint8_t> saveADent() {
        const ProcessResult first = run({}, "Space@2,Ctrl+S@3");
        EXPECT_EQ(first.status, 0) << first.err;
        EXPECT_NE(first.out.find("saved the normal map to normal_map.png"), std::string::npos) << first.out;
        return bytes("normal_map.png");
    }

    TempDir dir;
    const std::string shot = dir.file("shot.png");
};

constexpr const char* kAsked = "normal_map.png is there already, and this window did not load or save it";

TEST_F(SaveGuard, CtrlSInALaterSessionAsksAndCancelLeavesTheFile) {
    const std::vector<std::uint8_t> dented = saveADent();
    ASSERT_FALSE(dented.empty());
    const ProcessResult cancelled = run({}, "Ctrl+S@2,Escape@3");
    ASSERT_EQ(cancelled.status, 0) << cancelled.err;
    EXPECT_NE(cancelled.out.find(kAsked), std::string::npos) << cancelled.out;
    EXPECT_NE(cancelled.out.find("not saved: normal_map.png is as it was"), std::string::npos) << cancelled.out;
    EXPECT_EQ(cancelled.out.find("saved the normal map"), std::string::npos) << cancelled.out;
    EXPECT_EQ(bytes("normal_map.png"), dented);
    EXPECT_FALSE(exists("normal_map.1.png"));
}

TEST_F(SaveGuard, OverwriteKeepsThePreviousVersionBesideIt) {
    const std::vector<std::uint8_t> dented = saveADent();
    const ProcessResult overwritten = run({}, "Ctrl+S@2,O@3");
    ASSERT_EQ(overwritten.status, 0) << overwritten.err;
    EXPECT_NE(overwritten.out.find(kAsked), std::string::npos) << overwritten.out;
    EXPECT_NE(overwritten.out.find("saved the normal map to normal_map.png"), std::string::npos) << overwritten.out;
    EXPECT_EQ(bytes("normal_map.1.png"), dented) << "the earlier session's map, byte for byte";
    const Result<NormalMapImage> now = loadNormalMap(dir.file("normal_map.png"), 16384);
    ASSERT_TRUE(now) << now.error().message;
    // To 16-bit rounding.
    EXPECT_LT(largestTexelDifference(*now, flatNormalMap(now->width, now->height)), 1e-3f) << "the flat map, as asked";
    // Saved once this session, the file is the session's own: no question,
    // and the backup still holds the map from before the session.
    const std::vector<std::uint8_t> flat = bytes("normal_map.png");
    const ProcessResult again = run({}, "Ctrl+S@2,O@3,Space@4,Ctrl+S@5");
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(again.out.find(kAsked), again.out.rfind(kAsked)) << "asked once: " << again.out;
    EXPECT_EQ(bytes("normal_map.1.png"), flat);
    EXPECT_NE(bytes("normal_map.png"), flat) << "the second save, with the crater, went through";
}

TEST_F(SaveGuard, SaveAsWritesTheSuggestedNameAndLeavesTheFile) {
    const std::vector<std::uint8_t> dented = saveADent();
    const ProcessResult r = run({}, "Ctrl+S@2,A@3");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("saved the normal map to normal_map-2.png"), std::string::npos) << r.out;
    EXPECT_EQ(bytes("normal_map.png"), dented);
    EXPECT_TRUE(exists("normal_map-2.png"));
    EXPECT_FALSE(exists("normal_map.1.png")) << "nothing was replaced";
}

// The panel's question shows with the panel closed too: a modal over the
// middle of the window, where the sky is otherwise.
TEST_F(SaveGuard, TheQuestionIsOnScreen) {
    saveADent();
    ASSERT_EQ(run({"--normal-map", dir.file("normal_map.png")}).status, 0);
    const RgbImage plain = readRgbPng(shot);
    ASSERT_EQ(run({}, "Ctrl+S@2").status, 0);
    const RgbImage asked = readRgbPng(shot);
    int changed = 0;
    for (int y = 60; y < 80; ++y)
        for (int x = 10; x < 60; ++x)
            changed += glm::any(
                glm::greaterThan(glm::abs(glm::ivec3(asked.at(x, y)) - glm::ivec3(plain.at(x, y))), glm::ivec3(40)));
    // The modal's dark box covers that sky; a few sky pixels may show
    // between its text's letters.
    EXPECT_GT(changed, 50 * 20 / 2);
}

TEST_F(SaveGuard, TheMapAnEarlierSessionLeftIsOfferedAndLLoadsIt) {
    const std::vector<std::uint8_t> dented = saveADent();
    const RgbImage dentedShot = readRgbPng(shot);
    const ProcessResult r = run({}, "L@2,Ctrl+S@3");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("normal_map.png is here from an earlier session: L"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("loaded the normal map normal_map.png"), std::string::npos) << r.out;
    // Within a few levels (real time moves the orbiting objects a little).
    const MiddleAgreement m = compareMiddle(readRgbPng(shot), dentedShot);
    EXPECT_GT(m.agree, m.compared * 9 / 10) << "the dent is back";
    EXPECT_EQ(r.out.find(kAsked), std::string::npos) << "loaded by this session, so saved without a question";
    EXPECT_EQ(bytes("normal_map.1.png"), dented) << "and its version from before the session kept";

    const ProcessResult given = run({"--normal-map", dir.file("normal_map.png")});
    EXPECT_EQ(given.out.find("earlier session"), std::string::npos) << "no offer with --normal-map: " << given.out;
}

// An autosave made on a.png, which then changed: the dents are not put on
// the new a.png, and the window says what can be done.
class ForeignAutosave : public SaveGuard {
protected:
    void SetUp() override {
        SaveGuard::SetUp();
        ASSERT_EQ(renderMap({}).status, 0);
        ASSERT_EQ(run({"--normal-map", map}, "Space@2").status, 0);
        ASSERT_EQ(autosavesIn(dir.path()).size(), 1u);
        autosave = autosavesIn(dir.path())[0];
        kept = readFileBytes(autosave);
        const Result<NormalMapImage> loaded = loadNormalMap(autosave, 16384);
        ASSERT_TRUE(loaded) << loaded.error().message;
        keptMap = *loaded;
        ASSERT_EQ(renderMap({"--crater", "0,1,0"}).status, 0);
    }
    ProcessResult renderMap(const std::vector<std::string>& more) {
        std::vector<std::string> argv = {
            "render", "--out", dir.file("still.png"), "--size", "64x64", "--save-normal-map", map};
        argv.insert(argv.end(), more.begin(), more.end());
        return runDimple(argv);
    }

    const std::string map = dir.file("a.png");
    std::string autosave;
    std::vector<std::uint8_t> kept;
    NormalMapImage keptMap;
};

TEST_F(ForeignAutosave, IsNotRestoredAndTheWindowSaysWhatToDo) {
    const ProcessResult r = run({"--normal-map", map}, "Space@2");
    EXPECT_EQ(r.status, 2) << "a scripted run cannot ask, so it says so in its status";
    EXPECT_NE(r.err.find(autosave + ": it holds edits of another map"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("recovered onto this map (Ctrl+R) or discarded (Ctrl+D)"), std::string::npos) << r.err;
    EXPECT_EQ(readFileBytes(autosave), kept);
}

TEST_F(ForeignAutosave, DiscardingItLetsAutosavingGoOn) {
    const ProcessResult r = run({"--normal-map", map}, "Ctrl+D@2,Space@3");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("discarded " + autosave), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("unsaved edits kept in " + autosave), std::string::npos) << r.out;
    EXPECT_NE(readFileBytes(autosave), kept);
    const ProcessResult next = run({"--normal-map", map});
    EXPECT_NE(next.out.find("restored unsaved edits from " + autosave), std::string::npos) << next.out;
}

TEST_F(ForeignAutosave, RecoveringItPutsItsMapOnAndTheNextStartRestoresIt) {
    const ProcessResult r = run({"--normal-map", map}, "Ctrl+R@2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("recovered " + autosave + " onto the map"), std::string::npos) << r.out;
    // Written again, naming the new a.png, with the first session's texels.
    EXPECT_NE(readFileBytes(autosave), kept);
    const Result<NormalMapImage> now = loadNormalMap(autosave, 16384);
    ASSERT_TRUE(now) << now.error().message;
    // Half floats on the GPU between the two files.
    EXPECT_LT(largestTexelDifference(*now, keptMap), 1e-3f);
    const ProcessResult next = run({"--normal-map", map});
    ASSERT_EQ(next.status, 0) << next.err;
    EXPECT_NE(next.out.find("restored unsaved edits from " + autosave), std::string::npos) << next.out;
}

// An autosave from before the state folder, beside the map: the next start
// moves it there and restores it.
TEST_F(SaveGuard, AnAutosaveInTheOldPlaceMovesToTheStateFolder) {
    // No state folder to be had: the old place, as an older dimple did.
    const ProcessResult old = run({}, "Space@2", {"XDG_STATE_HOME=", "HOME="});
    ASSERT_EQ(old.status, 0) << old.err;
    ASSERT_TRUE(exists("normal_map.autosave.png")) << old.out;
    const std::vector<std::uint8_t> kept = bytes("normal_map.autosave.png");
    const ProcessResult r = run({});
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(autosavesIn(dir.path()).size(), 1u);
    const std::string moved = autosavesIn(dir.path())[0];
    EXPECT_NE(r.out.find("moved the autosave normal_map.autosave.png to " + moved), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("restored unsaved edits from " + moved), std::string::npos) << r.out;
    EXPECT_FALSE(exists("normal_map.autosave.png"));
    EXPECT_EQ(readFileBytes(moved), kept);
}

} // namespace
} // namespace dimple::test
