// The window's editing keys, driven as the window drives them: Space dents
// the ball where the crosshair looks (and nothing when it looks past), the
// Ctrl keys undo, redo and save, R resets, and +/- change the crater's size.

#include "app/surface_editor.h"
#include "gl/gl_fixture.h"
#include "support/temp_dir.h"

#include <GLFW/glfw3.h>

#include <cstring>

namespace dimple::test {
namespace {

int changedTexels(const NormalMapImage& a, const NormalMapImage& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.texels.size(); ++i)
        n += std::memcmp(&a.texels[i], &b.texels[i], sizeof(glm::vec4)) != 0;
    return n;
}

app::KeyEvent press(int key, int mods = 0) {
    return {key, mods, true};
}

class SurfaceEditorTest : public GlTest {
  protected:
    TempDir dir;
    Scene scene = demoScene();
    render::Renderer renderer{{16}, flatNormalMap(512, 256)};
    app::SurfaceEditor editor{renderer, dir.file("saved.png"), {0.2f, 0.04f}};
    // From the demo camera's side, straight at the ball's centre.
    const render::CameraPose atBall{{0.5f, 1.4f, 4.0f}, glm::vec3(0, 1, 0) - glm::vec3(0.5f, 1.4f, 4.0f), 60.0f};
    const render::CameraPose pastBall{{0.5f, 1.4f, 4.0f}, {1, 0, 0}, 60.0f};

    NormalMapImage map() { return renderer.normalMap().download(); }
};

TEST_F(SurfaceEditorTest, SpaceDentsWhereTheCrosshairLooksAndAMissDoesNothing) {
    const NormalMapImage flat = map();
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_SPACE), scene, pastBall));
    EXPECT_EQ(changedTexels(flat, map()), 0);
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_SPACE), scene, atBall));
    const NormalMapImage dented = map();
    EXPECT_GT(changedTexels(flat, dented), 500);
    // The ray meets the ball facing the camera: +Z and a little up and right,
    // which is u a little above 0.5, v a little above 0.5.
    float deepest = 0.0f;
    int at = 0;
    for (int i = 0; i < int(dented.texels.size()); ++i)
        if (dented.texels[i].w < deepest) deepest = dented.texels[i].w, at = i;
    EXPECT_NEAR(deepest, -0.04f, 2e-3f);
    EXPECT_GT(at % 512, 256);
    EXPECT_LT(at % 512, 300);
    EXPECT_GT(at / 512, 128);
    EXPECT_LT(at / 512, 150);
}

TEST_F(SurfaceEditorTest, CtrlZUndoesCtrlShiftZRedoesAndRResets) {
    const NormalMapImage flat = map();
    editor.applyKey(press(GLFW_KEY_SPACE), scene, atBall);
    const NormalMapImage dented = map();
    // Z alone is not undo.
    EXPECT_FALSE(editor.applyKey(press(GLFW_KEY_Z), scene, atBall));
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_Z, GLFW_MOD_CONTROL), scene, atBall));
    EXPECT_EQ(changedTexels(flat, map()), 0);
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT), scene, atBall));
    EXPECT_EQ(changedTexels(dented, map()), 0);
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_R), scene, atBall));
    EXPECT_EQ(changedTexels(flat, map()), 0);
    // Releases are not presses.
    EXPECT_FALSE(editor.applyKey({GLFW_KEY_SPACE, 0, false}, scene, atBall));
    EXPECT_EQ(changedTexels(flat, map()), 0);
}

TEST_F(SurfaceEditorTest, CtrlSSavesTheEditedMap) {
    editor.applyKey(press(GLFW_KEY_SPACE), scene, atBall);
    // S alone moves the camera.
    EXPECT_FALSE(editor.applyKey(press(GLFW_KEY_S), scene, atBall));
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_S, GLFW_MOD_CONTROL), scene, atBall));
    const Result<NormalMapImage> saved = loadNormalMap(dir.file("saved.png"), 16384);
    ASSERT_TRUE(saved) << saved.error().message;
    float deepest = 0.0f;
    for (const glm::vec4& t : saved->texels)
        deepest = std::min(deepest, t.w);
    EXPECT_NEAR(deepest, -0.04f, 2e-3f);
}

TEST_F(SurfaceEditorTest, PlusAndMinusResizeTheNextCrater) {
    const NormalMapImage flat = map();
    editor.applyKey(press(GLFW_KEY_SPACE), scene, atBall);
    const int normal = changedTexels(flat, map());
    editor.applyKey(press(GLFW_KEY_R), scene, atBall);
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_KP_ADD), scene, atBall));
    EXPECT_TRUE(editor.applyKey(press(GLFW_KEY_EQUAL, GLFW_MOD_SHIFT), scene, atBall));
    editor.applyKey(press(GLFW_KEY_SPACE), scene, atBall);
    const int bigger = changedTexels(flat, map());
    // Two steps of 1.25: about 1.56 times the radius, 2.4 times the area.
    EXPECT_GT(bigger, 2 * normal);
    editor.applyKey(press(GLFW_KEY_R), scene, atBall);
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(editor.applyKey(press(i % 2 ? GLFW_KEY_MINUS : GLFW_KEY_KP_SUBTRACT), scene, atBall));
    editor.applyKey(press(GLFW_KEY_SPACE), scene, atBall);
    EXPECT_LT(changedTexels(flat, map()), normal);
}

TEST_F(SurfaceEditorTest, OtherKeysAreLeftToTheWindow) {
    for (int key : {GLFW_KEY_N, GLFW_KEY_C, GLFW_KEY_W, GLFW_KEY_ESCAPE, GLFW_KEY_F12})
        EXPECT_FALSE(editor.applyKey(press(key), scene, atBall)) << key;
}

} // namespace
} // namespace dimple::test
