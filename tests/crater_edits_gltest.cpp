// A person's edits and their safety net: undo puts back exactly what was
// there, redo exactly what was undone, reset the map as loaded; the history
// stays bounded; a saved map loads and renders as the same ball, and a save
// that fails leaves the old file and the edits alone.

#include "app/surface_editor.h"
#include "gl/gl_fixture.h"
#include "render/surface_edits.h"
#include "sim/picking.h"
#include "support/sphere_map.h"
#include "support/temp_dir.h"

#include <algorithm>
#include <cstring>

namespace dimple::test {
namespace {

constexpr int kWidth = 256, kHeight = 128;

bool sameMap(const NormalMapImage& a, const NormalMapImage& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.texels.data(), b.texels.data(), a.texels.size() * sizeof(glm::vec4)) == 0;
}

struct Bench {
    render::Renderer renderer{{16}, paintedMap(kWidth, kHeight)};
    Crater toward(glm::vec3 direction) const {
        return craterAt(*pickFromCentre(renderer.mirrorBvh(0), direction, glm::mat4(1.0f)), 0.3f, 0.05f, 1.0f);
    }
    NormalMapImage map() { return renderer.normalMap(0).download(); }
    render::SurfaceEdits edits(render::EditLimits limits = {}) {
        return render::SurfaceEdits(renderer, render::History::Kept, limits);
    }
};

const glm::vec3 kPlaces[] = {{0, 0, 1}, {0.1f, 0.1f, 1}, {0, 1, 0}, {0, 0.1f, -1}};

class SurfaceEditsTest : public GlTest {};

TEST_F(SurfaceEditsTest, UndoRestoresEachPreviousMapBitExactly) {
    Bench bench;
    render::SurfaceEdits edits = bench.edits();
    std::vector<NormalMapImage> states{bench.map()};
    for (glm::vec3 place : kPlaces) {
        ASSERT_TRUE(edits.apply(edit::Press{0, bench.toward(place)}));
        states.push_back(bench.map());
        EXPECT_FALSE(sameMap(states.back(), states[states.size() - 2]));
    }
    for (std::size_t i = states.size() - 1; i-- > 0;) {
        ASSERT_TRUE(edits.apply(edit::Undo{0}));
        EXPECT_TRUE(sameMap(bench.map(), states[i])) << "after undoing to state " << i;
    }
    EXPECT_FALSE(edits.apply(edit::Undo{0}));
    EXPECT_TRUE(sameMap(bench.map(), states[0]));
}

TEST_F(SurfaceEditsTest, RedoReappliesBitExactlyUntilANewCrater) {
    Bench bench;
    render::SurfaceEdits edits = bench.edits();
    edits.apply(edit::Press{0, bench.toward(kPlaces[0])});
    edits.apply(edit::Press{0, bench.toward(kPlaces[1])});
    const NormalMapImage pressed = bench.map();
    edits.apply(edit::Undo{0});
    edits.apply(edit::Undo{0});
    EXPECT_TRUE(edits.apply(edit::Redo{0}));
    EXPECT_TRUE(edits.apply(edit::Redo{0}));
    EXPECT_FALSE(edits.apply(edit::Redo{0}));
    EXPECT_TRUE(sameMap(bench.map(), pressed));

    edits.apply(edit::Undo{0});
    edits.apply(edit::Press{0, bench.toward(kPlaces[2])});
    // A new crater forks the history: what was undone is gone.
    EXPECT_FALSE(edits.apply(edit::Redo{0}));
    EXPECT_EQ(edits.undoSteps(0), 2u);
}

// The panel's crater time: measured only while someone can read it, since
// the fences stall the pipeline.
TEST_F(SurfaceEditsTest, PressesAreTimedOnlyWhenFenced) {
    Bench bench;
    render::SurfaceEdits edits = bench.edits();
    ASSERT_TRUE(edits.apply(edit::Press{0, bench.toward(kPlaces[0])}));
    EXPECT_FALSE(edits.lastPressMs());
    edits.setFenced(true);
    ASSERT_TRUE(edits.apply(edit::Press{0, bench.toward(kPlaces[1])}));
    ASSERT_TRUE(edits.lastPressMs());
    EXPECT_GT(*edits.lastPressMs(), 0.0);
    edits.setFenced(false);
    ASSERT_TRUE(edits.apply(edit::Press{0, bench.toward(kPlaces[2])}));
    EXPECT_FALSE(edits.lastPressMs()) << "an older crater's time would pass for this one's";
}

TEST_F(SurfaceEditsTest, ResetRestoresTheLoadedMapAndCanBeUndone) {
    Bench bench;
    const NormalMapImage loaded = bench.map();
    render::SurfaceEdits edits = bench.edits();
    edits.apply(edit::Press{0, bench.toward(kPlaces[0])});
    edits.apply(edit::Press{0, bench.toward(kPlaces[3])});
    const NormalMapImage dented = bench.map();
    edits.apply(edit::Reset{0});
    EXPECT_TRUE(sameMap(bench.map(), loaded));
    ASSERT_TRUE(edits.apply(edit::Undo{0}));
    EXPECT_TRUE(sameMap(bench.map(), dented));
    ASSERT_TRUE(edits.apply(edit::Redo{0}));
    EXPECT_TRUE(sameMap(bench.map(), loaded));
}

// The state names the texels: back to the loaded ones by any road is the
// loaded state, which is how the editor tells unsaved work from none.
TEST_F(SurfaceEditsTest, StatesFollowTheTexels) {
    Bench bench;
    render::SurfaceEdits edits = bench.edits();
    const std::uint64_t loaded = edits.state(0);
    edits.apply(edit::Press{0, bench.toward(kPlaces[0])});
    const std::uint64_t one = edits.state(0);
    edits.apply(edit::Press{0, bench.toward(kPlaces[3])});
    const std::uint64_t two = edits.state(0);
    EXPECT_NE(one, loaded);
    EXPECT_NE(two, one);
    edits.apply(edit::Reset{0});
    EXPECT_EQ(edits.state(0), loaded) << "reset";
    edits.apply(edit::Undo{0});
    EXPECT_EQ(edits.state(0), two);
    edits.apply(edit::Undo{0});
    EXPECT_EQ(edits.state(0), one);
    edits.apply(edit::Redo{0});
    EXPECT_EQ(edits.state(0), two);
    edits.apply(edit::Undo{0});
    edits.apply(edit::Press{0, bench.toward(kPlaces[1])});
    EXPECT_NE(edits.state(0), two) << "a new crater after an undo is a new state";
    EXPECT_NE(edits.state(0), one);
}

// Read back in bands of a few rows, the map is the one read at once.
TEST_F(SurfaceEditsTest, BandedDownloadReadsTheWholeMap) {
    Bench bench;
    const NormalMapImage whole = bench.renderer.normalMap(0).download();
    const NormalMapImage banded = bench.renderer.normalMap(0).download(3 * kWidth * sizeof(glm::vec4) + 5);
    EXPECT_TRUE(sameMap(whole, banded));
    // And both are what was uploaded, to half-float precision (2^-11 of
    // values up to 1).
    const NormalMapImage painted = paintedMap(kWidth, kHeight);
    float worst = 0.0f;
    for (std::size_t i = 0; i < painted.texels.size(); ++i) {
        const glm::vec4 d = glm::abs(painted.texels[i] - whole.texels[i]);
        worst = std::max({worst, d.x, d.y, d.z, d.w});
    }
    EXPECT_LT(worst, 1e-3f);
}

TEST_F(SurfaceEditsTest, HistoryIsBoundedInStepsAndBytes) {
    Bench bench;
    render::SurfaceEdits bySteps = bench.edits({3, std::size_t(1) << 30});
    for (int i = 0; i < 6; ++i) bySteps.apply(edit::Press{0, bench.toward(kPlaces[i % 4])});
    EXPECT_EQ(bySteps.undoSteps(0), 3u);

    // A whole-map reset of 256x128 half-float RGBA is 256 KiB: over this budget.
    render::SurfaceEdits byBytes = bench.edits({100, 200 << 10});
    for (int i = 0; i < 40; ++i) byBytes.apply(edit::Press{0, bench.toward(kPlaces[i % 4])});
    EXPECT_LT(byBytes.undoSteps(0), 40u);
    EXPECT_GT(byBytes.undoSteps(0), 0u);
    byBytes.apply(edit::Reset{0});
    EXPECT_EQ(byBytes.undoSteps(0), 0u);
}

// `render` and `bench` run the window's edits without history: the same
// commands must leave the same bits, so what they show is what the window would.
TEST_F(SurfaceEditsTest, WithAndWithoutHistoryTheSameCommandsLeaveTheSameBits) {
    Bench kept, none;
    render::SurfaceEdits withHistory = kept.edits();
    render::SurfaceEdits without(none.renderer, render::History::None);
    NormalMapImage replacement = paintedMap(kWidth, kHeight);
    replacement.texels[5].w = 0.25f;
    const std::vector<EditCommand> commands = {
        edit::Press{0, kept.toward(kPlaces[0])}, edit::Press{0, kept.toward(kPlaces[1])}, edit::Replace{0, replacement},
        edit::Press{0, kept.toward(kPlaces[2])}, edit::Press{0, kept.toward(kPlaces[3])}};
    for (std::size_t i = 0; i < commands.size(); ++i) {
        EXPECT_EQ(withHistory.apply(commands[i]), without.apply(commands[i])) << "command " << i;
        EXPECT_TRUE(sameMap(kept.map(), none.map())) << "after command " << i;
    }
    EXPECT_FALSE(sameMap(none.map(), replacement)) << "the craters after the replacement show";
}

TEST_F(SurfaceEditsTest, WithoutHistoryNothingIsKept) {
    Bench bench;
    render::SurfaceEdits edits(bench.renderer, render::History::None);
    // After the first press: the stamp makes its vertex buffer then.
    ASSERT_TRUE(edits.apply(edit::Press{0, bench.toward(kPlaces[0])}));
    const int live = gl::liveObjectCount();
    for (glm::vec3 place : kPlaces) ASSERT_TRUE(edits.apply(edit::Press{0, bench.toward(place)}));
    ASSERT_TRUE(edits.apply(edit::Replace{0, paintedMap(kWidth, kHeight)}));
    EXPECT_EQ(edits.historyBytes(), 0u);
    EXPECT_EQ(gl::liveObjectCount(), live) << "no patch outlives its press";
    const NormalMapImage now = bench.map();
    EXPECT_FALSE(edits.apply(edit::Undo{0}));
    EXPECT_FALSE(edits.apply(edit::Reset{0})) << "no copy of the map as loaded to go back to";
    EXPECT_TRUE(sameMap(bench.map(), now));
    // With history, the map as loaded alone is a whole map's worth.
    EXPECT_GE(bench.edits().historyBytes(), std::size_t(kWidth) * kHeight * 8);
}

TEST_F(SurfaceEditsTest, SavedMapLoadsAndRendersTheSameBall) {
    TempDir dir;
    Bench bench;
    render::SurfaceEdits edits = bench.edits();
    for (glm::vec3 place : kPlaces) edits.apply(edit::Press{0, bench.toward(place)});
    const std::string path = dir.file("dented.png");
    ASSERT_TRUE(edits.save(0, path));

    const Result<NormalMapImage> loaded = loadNormalMap(path, 16384);
    ASSERT_TRUE(loaded) << loaded.error().message;
    render::Renderer reopened({16}, *loaded);
    const NormalMapImage before = bench.map(), after = reopened.normalMap(0).download();
    for (std::size_t i = 0; i < before.texels.size(); ++i)
        // 16-bit file steps (3e-5) under half-float steps (5e-4 near 1).
        ASSERT_LT(glm::distance(before.texels[i], after.texels[i]), 1e-3f) << "texel " << i;

    Scene scene;
    scene.objects.clear();
    scene.camera.position = {0.3f, 1.3f, 2.6f};
    for (render::MirrorView view : {render::MirrorView::Normals, render::MirrorView::Shaded}) {
        FrameRequest request;
        request.view = view;
        request.cubeSize = 16;
        const RgbImage a = renderFrame(bench.renderer, scene, request), b = renderFrame(reopened, scene, request);
        int differ = 0;
        for (std::size_t i = 0; i < a.rgb.size(); ++i) {
            // A normal a rounding step off can tip an 8-bit value over.
            ASSERT_LE(std::abs(int(a.rgb[i]) - int(b.rgb[i])), 1) << "byte " << i;
            differ += a.rgb[i] != b.rgb[i];
        }
        EXPECT_LT(differ, int(a.rgb.size() / 100));
    }
}

TEST_F(SurfaceEditsTest, FailedSaveSaysWhyAndKeepsTheOldFileAndTheEdits) {
    TempDir dir;
    Bench bench;
    render::SurfaceEdits edits = bench.edits();
    edits.apply(edit::Press{0, bench.toward(kPlaces[0])});
    const std::string path = dir.file("map.png");
    ASSERT_TRUE(edits.save(0, path));
    const std::vector<std::uint8_t> old = readFileBytes(path);

    edits.apply(edit::Press{0, bench.toward(kPlaces[1])});
    const NormalMapImage edited = bench.map();
    const Status missing = edits.save(0, dir.file("no/such/dir/map.png"));
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("no/such/dir/map.png"), std::string::npos) << missing.error().message;
    {
        // The disk fills half-way through the new file.
        FileSizeLimit limit(1000);
        const Status full = edits.save(0, path);
        ASSERT_FALSE(full);
        EXPECT_NE(full.error().message.find("cannot save"), std::string::npos) << full.error().message;
    }
    EXPECT_EQ(readFileBytes(path), old);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.png"});
    EXPECT_TRUE(sameMap(bench.map(), edited));
    EXPECT_EQ(edits.undoSteps(0), 2u);
    // And once there is room, the same edits save.
    EXPECT_TRUE(edits.save(0, path));
    EXPECT_NE(readFileBytes(path), old);
}

TEST_F(SurfaceEditsTest, SavePathIsTheOptionThenTheMapsFileThenTheWorkingDirectory) {
    EXPECT_EQ(app::editSavePath("out.png", "in.png"), "out.png");
    EXPECT_EQ(app::editSavePath("", "in.png"), "in.png");
    EXPECT_EQ(app::editSavePath("", ""), "normal_map.png");
}

TEST_F(SurfaceEditsTest, ReleasesEveryGlObject) {
    const int live = gl::liveObjectCount();
    {
        Bench bench;
        render::SurfaceEdits edits = bench.edits();
        edits.apply(edit::Press{0, bench.toward(kPlaces[0])});
        edits.apply(edit::Reset{0});
        edits.apply(edit::Undo{0});
    }
    EXPECT_EQ(gl::liveObjectCount(), live);
}

} // namespace
} // namespace dimple::test
