// The editing commands the window's keys and panel give (which key gives
// which: key_bindings_test): a crater where the crosshair looks (and nothing
// when it looks past), undo, redo, reset, save, a larger or smaller crater,
// and the unsaved edits kept across a restart.

#include "app/surface_editor.h"
#include "gl/gl_fixture.h"
#include "support/map_compare.h"
#include "support/temp_dir.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace dimple::test {
namespace {

class SurfaceEditorTest : public GlTest {
protected:
    TempDir dir;
    Scene scene = demoScene();
    render::Renderer renderer{{16}, flatNormalMap(512, 256)};
    app::SaveGuard files;
    app::SurfaceEditor editor{renderer, dir.file("saved.png"), {0.2f, 0.04f}};
    // From the demo camera's side, straight at the ball's centre.
    const render::CameraPose atBall{{0.5f, 1.4f, 4.0f}, glm::vec3(0, 1, 0) - glm::vec3(0.5f, 1.4f, 4.0f), 60.0f};
    const render::CameraPose pastBall{{0.5f, 1.4f, 4.0f}, {1, 0, 0}, 60.0f};

    NormalMapImage map() { return renderer.normalMap(0).download(); }
};

TEST_F(SurfaceEditorTest, ACraterLandsWhereTheCrosshairLooksAndAMissDoesNothing) {
    const NormalMapImage flat = map();
    EXPECT_FALSE(editor.pressAtCrosshair(scene, pastBall));
    EXPECT_EQ(changedTexels(flat, map()), 0);
    EXPECT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const NormalMapImage dented = map();
    EXPECT_GT(changedTexels(flat, dented), 500);
    // The crosshair looks at the ball's centre, so it meets the surface where
    // the normal points back at the camera. In the map's layout (README: u
    // east from the seam at -Z, v north from the south pole) that is this
    // texel; the deepest texel is the one whose centre is nearest.
    const glm::vec3 n = glm::normalize(atBall.position - scene.mirrors[0].center);
    const glm::vec2 uv{0.5f + std::atan2(n.x, n.z) / glm::two_pi<float>(), 0.5f + std::asin(n.y) / glm::pi<float>()};
    float deepest = 0.0f;
    int at = 0;
    for (int i = 0; i < int(dented.texels.size()); ++i)
        if (dented.texels[i].w < deepest) deepest = dented.texels[i].w, at = i;
    EXPECT_NEAR(float(at % 512) + 0.5f, uv.x * 512.0f, 1.0f);
    EXPECT_NEAR(float(at / 512) + 0.5f, uv.y * 256.0f, 1.0f);
    // That centre is within half a texel's diagonal (0.009 m here) of the
    // crater's; there the profile, -depth (1 - 8 (d/r)^2) near its bottom,
    // is 6e-4 m short of the full depth.
    EXPECT_NEAR(deepest, -0.04f, 1e-3f);
}

// `render --crater` and the window's starting craters: one path, so the
// same bits, though only the window keeps a history.
TEST_F(SurfaceEditorTest, TheCommandLinesCratersLeaveTheSameMapAsRendersOwn) {
    const std::vector<glm::vec3> directions = {{0, 0, 1}, {0.3f, 0.5f, 1}, {0, -1, 0.1f}};
    ASSERT_TRUE(editor.pressCraters(scene, directions));
    render::Renderer headless{{16}, flatNormalMap(512, 256)};
    render::SurfaceEdits edits(headless, render::History::None);
    ASSERT_TRUE(app::pressCraters(edits, headless, scene, directions, editor.craterSize()));
    const NormalMapImage a = map(), b = headless.normalMap(0).download();
    EXPECT_GT(changedTexels(flatNormalMap(512, 256), a), 1000);
    EXPECT_EQ(changedTexels(a, b), 0);
    EXPECT_EQ(editor.undoSteps(), directions.size());
}

TEST_F(SurfaceEditorTest, UndoRedoAndResetPutBackWhatWasThere) {
    const NormalMapImage flat = map();
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const NormalMapImage dented = map();
    EXPECT_TRUE(editor.undo());
    EXPECT_EQ(changedTexels(flat, map()), 0);
    EXPECT_FALSE(editor.undo()) << "nothing left to undo";
    EXPECT_TRUE(editor.redo());
    EXPECT_EQ(changedTexels(dented, map()), 0);
    EXPECT_FALSE(editor.redo()) << "nothing left to redo";
    editor.reset();
    EXPECT_EQ(changedTexels(flat, map()), 0);
    EXPECT_TRUE(editor.undo()) << "a reset is a step like any other";
    EXPECT_EQ(changedTexels(dented, map()), 0);
}

TEST_F(SurfaceEditorTest, SaveWritesTheEditedMap) {
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    ASSERT_TRUE(editor.save(files));
    const Result<NormalMapImage> saved = loadNormalMap(dir.file("saved.png"), 16384);
    ASSERT_TRUE(saved) << saved.error().message;
    float deepest = 0.0f;
    for (const glm::vec4& t : saved->texels) deepest = std::min(deepest, t.w);
    // As the crater above, and 16-bit steps (1.5e-5) on top.
    EXPECT_NEAR(deepest, -0.04f, 1e-3f);
}

// Save as into a place that cannot be written: the edits stay unsaved, and
// the next plain save still goes where it went before.
TEST_F(SurfaceEditorTest, AFailedSaveAsKeepsTheSavePathItHad) {
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const Status failed = editor.saveAs(dir.file("missing/elsewhere.png"), files);
    ASSERT_FALSE(failed);
    EXPECT_NE(failed.error().message.find("missing"), std::string::npos) << failed.error().message;
    EXPECT_EQ(editor.savePath(), dir.file("saved.png"));
    EXPECT_TRUE(editor.unsaved());
    ASSERT_TRUE(editor.save(files));
    EXPECT_TRUE(std::filesystem::exists(dir.file("saved.png")));
    EXPECT_FALSE(editor.unsaved());
    ASSERT_TRUE(editor.saveAs(dir.file("other.png"), files));
    EXPECT_EQ(editor.savePath(), dir.file("other.png")) << "a save as that worked moves later saves there";
}

TEST_F(SurfaceEditorTest, ScalingTheCraterScalesTheNextOneAndKeepsItsShape) {
    const NormalMapImage flat = map();
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const int normal = changedTexels(flat, map());
    editor.reset();
    editor.scaleCrater(1.25f);
    editor.scaleCrater(1.25f);
    EXPECT_FLOAT_EQ(editor.craterSize().depthM / editor.craterSize().radiusM, 0.04f / 0.2f);
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const int bigger = changedTexels(flat, map());
    // 1.56 times the radius, 2.4 times the area.
    EXPECT_GT(bigger, 2 * normal);
    editor.reset();
    for (int i = 0; i < 4; ++i) editor.scaleCrater(1.0f / 1.25f);
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    EXPECT_LT(changedTexels(flat, map()), normal);
}

TEST_F(SurfaceEditorTest, UnsavedFollowsWhatTheMapHoldsNotHowManyStepsWereTaken) {
    EXPECT_FALSE(editor.unsaved());
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    EXPECT_TRUE(editor.unsaved());
    editor.undo();
    EXPECT_FALSE(editor.unsaved()) << "back to the map as loaded";
    editor.redo();
    EXPECT_TRUE(editor.unsaved());
    ASSERT_TRUE(editor.save(files));
    EXPECT_FALSE(editor.unsaved());
    editor.undo();
    EXPECT_TRUE(editor.unsaved()) << "the file has the crater, the map no longer";
    editor.redo();
    EXPECT_FALSE(editor.unsaved());
    editor.reset();
    EXPECT_TRUE(editor.unsaved());
}

TEST_F(SurfaceEditorTest, KeptEditsComeBackInTheNextEditorAsOneUndoableStep) {
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const NormalMapImage dented = map();
    const auto kept = editor.keepUnsaved();
    ASSERT_TRUE(kept) << kept.error().message;
    EXPECT_TRUE(*kept);
    EXPECT_EQ(editor.autosavePath(), dir.file("saved.autosave.png"));
    EXPECT_FALSE(std::filesystem::exists(dir.file("saved.png"))) << "the map's own file is not written";

    render::Renderer next{{16}, flatNormalMap(512, 256)};
    app::SurfaceEditor again{next, dir.file("saved.png"), {}};
    const std::vector<app::SurfaceEditor::Note> notes = again.restoreAutosave(16384);
    ASSERT_EQ(notes.size(), 1u);
    const app::SurfaceEditor::Note& note = notes[0];
    EXPECT_FALSE(note.error) << note.text;
    EXPECT_LT(largestTexelDifference(dented, next.normalMap(0).download()), 1e-3f);
    EXPECT_TRUE(again.unsaved());
    EXPECT_EQ(again.undoSteps(), 1u);
    ASSERT_TRUE(again.undo());
    EXPECT_EQ(changedTexels(flatNormalMap(512, 256), next.normalMap(0).download()), 0);
    EXPECT_FALSE(again.unsaved());
    // Only a save lets the autosave go.
    ASSERT_TRUE(again.keepUnsaved());
    EXPECT_TRUE(std::filesystem::exists(dir.file("saved.autosave.png")));
    ASSERT_TRUE(again.save(files));
    EXPECT_FALSE(std::filesystem::exists(dir.file("saved.autosave.png")));
}

TEST_F(SurfaceEditorTest, AnAutosaveOfAnotherMapIsNeitherRestoredNorReplaced) {
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const NormalMapImage dented = map();
    ASSERT_TRUE(editor.keepUnsaved());
    const std::vector<std::uint8_t> kept = readFileBytes(dir.file("saved.autosave.png"));
    // Another map, saved to the same file: the autosave is not its.
    NormalMapImage other = flatNormalMap(512, 256);
    other.texels[7].w = 0.25f;
    render::Renderer next{{16}, other};
    app::SurfaceEditor again{next, dir.file("saved.png"), {}};
    const std::vector<app::SurfaceEditor::Note> notes = again.restoreAutosave(16384);
    ASSERT_EQ(notes.size(), 1u);
    const app::SurfaceEditor::Note& note = notes[0];
    EXPECT_TRUE(note.error);
    EXPECT_NE(note.text.find("another map"), std::string::npos) << note.text;
    EXPECT_EQ(changedTexels(other, next.normalMap(0).download()), 0);
    ASSERT_TRUE(again.pressAtCrosshair(scene, atBall));
    EXPECT_FALSE(again.keepUnsaved());
    EXPECT_EQ(readFileBytes(dir.file("saved.autosave.png")), kept);
    ASSERT_TRUE(again.foreignAutosave());
    EXPECT_TRUE(again.foreignAutosave()->recoverable) << "the same size";
    // Asked to, it puts that map on this one, as a step, and keeps autosaving.
    ASSERT_TRUE(again.recoverForeignAutosave(16384));
    EXPECT_FALSE(again.foreignAutosave());
    EXPECT_LT(largestTexelDifference(dented, next.normalMap(0).download()), 1e-3f);
    EXPECT_TRUE(again.undo());
    const auto keptNow = again.keepUnsaved();
    ASSERT_TRUE(keptNow) << keptNow.error().message;
}

TEST_F(SurfaceEditorTest, AnAutosaveOfAnotherMapCanBeDiscardedAndAutosavingGoesOn) {
    ASSERT_TRUE(saveNormalMap(dir.file("saved.autosave.png"), flatNormalMap(64, 32)));
    ASSERT_EQ(editor.restoreAutosave(16384).size(), 1u);
    ASSERT_TRUE(editor.foreignAutosave());
    EXPECT_FALSE(editor.foreignAutosave()->recoverable) << "another size";
    EXPECT_FALSE(editor.recoverForeignAutosave(16384));
    ASSERT_TRUE(editor.discardForeignAutosave());
    EXPECT_FALSE(std::filesystem::exists(dir.file("saved.autosave.png")));
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    const auto kept = editor.keepUnsaved();
    ASSERT_TRUE(kept && *kept);
    EXPECT_TRUE(std::filesystem::exists(dir.file("saved.autosave.png")));
}

TEST_F(SurfaceEditorTest, SavingDeletesTheAutosave) {
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    ASSERT_TRUE(editor.keepUnsaved());
    ASSERT_TRUE(std::filesystem::exists(dir.file("saved.autosave.png")));
    ASSERT_TRUE(editor.save(files));
    EXPECT_FALSE(std::filesystem::exists(dir.file("saved.autosave.png")));
    EXPECT_TRUE(std::filesystem::exists(dir.file("saved.png")));
}

TEST_F(SurfaceEditorTest, AnAutosaveThatNamesNoMapIsNeitherRestoredNorReplaced) {
    ASSERT_TRUE(saveNormalMap(dir.file("saved.autosave.png"), flatNormalMap(64, 32)));
    const std::vector<app::SurfaceEditor::Note> notes = editor.restoreAutosave(16384);
    ASSERT_EQ(notes.size(), 1u);
    const app::SurfaceEditor::Note& note = notes[0];
    EXPECT_TRUE(note.error);
    EXPECT_NE(note.text.find("does not name the map"), std::string::npos) << note.text;
    EXPECT_FALSE(editor.unsaved());
    ASSERT_TRUE(editor.pressAtCrosshair(scene, atBall));
    EXPECT_FALSE(editor.keepUnsaved()) << "keeping the edits would replace that file";
    const auto still = loadNormalMap(dir.file("saved.autosave.png"), 16384);
    ASSERT_TRUE(still);
    EXPECT_EQ(still->width, 64);
}

// Dents made after a save are autosaved as edits of the saved file, as a
// later start reads it: that start restores them rather than calling them
// another map's.
TEST_F(SurfaceEditorTest, DentsAfterASaveComeBackOnTheSavedFile) {
    const app::AutosavePlace place{dir.file("state"), "", dir.path()};
    app::SurfaceEditor first{renderer, dir.file("map.png"), {0.2f, 0.04f}, place};
    ASSERT_TRUE(first.pressAtCrosshair(scene, atBall));
    ASSERT_TRUE(first.save(files));
    ASSERT_TRUE(
        first.pressAtCrosshair(scene, {{-0.5f, 1.4f, 4.0f}, glm::vec3(0, 1, 0) - glm::vec3(-0.5f, 1.4f, 4.0f), 60.0f}));
    const auto kept = first.keepUnsaved();
    ASSERT_TRUE(kept && *kept);
    const NormalMapImage twice = map();

    const Result<NormalMapImage> saved = loadNormalMap(dir.file("map.png"), 16384);
    ASSERT_TRUE(saved) << saved.error().message;
    render::Renderer again{{16}, *saved};
    app::SurfaceEditor second{
        again, dir.file("map.png"), {0.2f, 0.04f}, {dir.file("state"), dir.file("map.png"), dir.path()}};
    EXPECT_EQ(second.autosavePath(), first.autosavePath()) << "keyed on the file, wherever it was loaded from";
    const std::vector<app::SurfaceEditor::Note> notes = second.restoreAutosave(16384);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_FALSE(notes[0].error) << notes[0].text;
    EXPECT_FALSE(second.foreignAutosave());
    // To the autosave's 16-bit rounding.
    EXPECT_LT(largestTexelDifference(again.normalMap(0).download(), twice), 1e-3f);
}

} // namespace
} // namespace dimple::test
