#include "core/capture_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace dimple {
namespace {

const CaptureSetup kSetup{{0, 0, 0}, 0.5f, 256, 1};

TrackedObject at(std::size_t object, glm::vec3 p, std::uint64_t look = 7) {
    return {trackedId(object, 0), {p, 0.3f}, look};
}

int faceBit(int face) { return 1 << face; }

TEST(CaptureTracker, FirstFrameRendersEveryFace) {
    CaptureTracker t;
    const TrackedObject objects[] = {at(0, {3, 0, 0})};
    EXPECT_EQ(t.staleFaces(kSetup, objects), CaptureTracker::kAllFaces);
}

TEST(CaptureTracker, StaticSceneRendersNothing) {
    CaptureTracker t;
    const TrackedObject objects[] = {at(0, {3, 0, 0}), at(1, {0, 0, -4})};
    t.staleFaces(kSetup, objects);
    EXPECT_EQ(t.staleFaces(kSetup, objects), 0);
    EXPECT_EQ(t.staleFaces(kSetup, objects), 0);
}

TEST(CaptureTracker, MovingObjectRepaintsOnlyTheFacesItIsSeenIn) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at(0, {3, 0, 0}), at(1, {0, 0, -4})};
    t.staleFaces(kSetup, objects);
    objects[0] = at(0, {3, 0.1f, 0}); // still straight along +X
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(0));
}

TEST(CaptureTracker, ObjectCrossingAFaceEdgeRepaintsBothFaces) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at(0, {3, 0, 1})};
    t.staleFaces(kSetup, objects);
    objects[0] = at(0, {1, 0, 3}); // from the +X face into the +Z face
    const int mask = t.staleFaces(kSetup, objects);
    EXPECT_TRUE(mask & faceBit(0)) << "the face it left still shows it";
    EXPECT_TRUE(mask & faceBit(4)) << "the face it entered does not show it yet";
    EXPECT_FALSE(mask & faceBit(1)) << "-X never saw it";
}

TEST(CaptureTracker, ChangedLookRepaintsWithoutMoving) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at(0, {0, 0, 3}, 1)};
    t.staleFaces(kSetup, objects);
    objects[0].look = 2;
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(4));
}

TEST(CaptureTracker, AppearingAndVanishingObjectsRepaint) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at(0, {0, 0, 3})};
    t.staleFaces(kSetup, objects);
    objects.push_back(at(1, {0, -3, 0}));
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(3));
    objects.pop_back();
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(3));
}

TEST(CaptureTracker, MovingMirrorOrNewSkyRepaintsEverything) {
    CaptureTracker t;
    const TrackedObject objects[] = {at(0, {3, 0, 0})};
    t.staleFaces(kSetup, objects);
    CaptureSetup moved = kSetup;
    moved.center.x += 0.01f;
    EXPECT_EQ(t.staleFaces(moved, objects), CaptureTracker::kAllFaces);
    CaptureSetup sky = moved;
    sky.globalLook = 99;
    EXPECT_EQ(t.staleFaces(sky, objects), CaptureTracker::kAllFaces);
    t.invalidate();
    EXPECT_EQ(t.staleFaces(sky, objects), CaptureTracker::kAllFaces);
}

bool contains(const PixelRect& outer, const PixelRect& inner) {
    return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width &&
           inner.y + inner.height <= outer.y + outer.height;
}

TEST(CaptureTracker, EverythingChangedRedrawsEveryTexel) {
    CaptureTracker t;
    const TrackedObject objects[] = {at(0, {3, 0, 0})};
    t.staleFaces(kSetup, objects);
    for (const PixelRect& r : t.staleTexels()) EXPECT_EQ(r, (PixelRect{0, 0, 256, 256}));
    CaptureSetup bigger = kSetup;
    bigger.cubeSize = 512;
    t.staleFaces(bigger, objects);
    for (const PixelRect& r : t.staleTexels()) EXPECT_EQ(r, (PixelRect{0, 0, 512, 512}));
}

// A small object moving in one face: only its old and new places there are
// drawn again, a small part of the face; the faces it is not in, nothing.
TEST(CaptureTracker, AMovingObjectRedrawsWhereItWasAndWhereItIs) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at(0, {0, 0, 4}), at(1, {3, 0, 0})};
    t.staleFaces(kSetup, objects);
    objects[0] = at(0, {0.4f, 0.2f, 4});
    ASSERT_EQ(t.staleFaces(kSetup, objects), faceBit(4));
    const glm::mat4 viewProj = cubeFaceProjection(kSetup.zNear) * cubeFaceView(kSetup.center, 4);
    const PixelRect& r = t.staleTexels()[4];
    EXPECT_TRUE(contains(r, pixelBounds(viewProj, {{0, 0, 4}, 0.3f}, {256, 256}))) << "where it was";
    EXPECT_TRUE(contains(r, pixelBounds(viewProj, {{0.4f, 0.2f, 4}, 0.3f}, {256, 256}))) << "where it is";
    // A 0.3 m sphere 4 m away spans about 20 of the face's 256 texels.
    EXPECT_LT(r.width * r.height, 256 * 256 / 16);
    for (int face : {0, 1, 2, 3, 5}) EXPECT_EQ(t.staleTexels()[std::size_t(face)], PixelRect{}) << face;
    EXPECT_EQ(t.staleFaces(kSetup, objects), 0);
    for (const PixelRect& rect : t.staleTexels()) EXPECT_EQ(rect, PixelRect{}) << "a still frame redraws nothing";
}

glm::mat4 faceViewProj(int face) { return cubeFaceProjection(kSetup.zNear) * cubeFaceView(kSetup.center, face); }

// Sorting the draws (by material, say) reorders the list every frame; the
// objects themselves did not change, so neither does any face.
TEST(CaptureTracker, AShuffledListCapturesNothing) {
    CaptureTracker t;
    std::vector<TrackedObject> objects;
    for (std::size_t i = 0; i < 12; ++i) {
        const float a = float(i) * 0.5f;
        objects.push_back(at(i, {3.0f * std::cos(a), float(i % 3) - 1.0f, 3.0f * std::sin(a)}, i));
    }
    t.staleFaces(kSetup, objects);
    std::mt19937 rng(5);
    for (int frame = 0; frame < 4; ++frame) {
        std::shuffle(objects.begin(), objects.end(), rng);
        EXPECT_EQ(t.staleFaces(kSetup, objects), 0) << frame;
        for (const PixelRect& r : t.staleTexels()) EXPECT_EQ(r, PixelRect{}) << frame;
    }
}

// One object gone, one new, the rest reordered: the texels to draw again
// are the gone one's bounds in its face and the new one's in its, no more.
TEST(CaptureTracker, ARemovedAndAnAddedObjectStaleExactlyTheirBounds) {
    CaptureTracker t;
    const TrackedObject kept[] = {at(0, {3, 0, 0}), at(2, {0, -3, 0})};
    const TrackedObject removed = at(1, {0.2f, 0, 4}), added = at(3, {0, 3, 0.2f});
    const TrackedObject before[] = {kept[0], removed, kept[1]};
    t.staleFaces(kSetup, before);
    const TrackedObject after[] = {kept[1], added, kept[0]};
    ASSERT_EQ(t.staleFaces(kSetup, after), faceBit(4) | faceBit(2));
    EXPECT_EQ(t.staleTexels()[4], pixelBounds(faceViewProj(4), removed.bounds, {256, 256})) << "where it was";
    EXPECT_EQ(t.staleTexels()[2], pixelBounds(faceViewProj(2), added.bounds, {256, 256})) << "where it is";
    for (int face : {0, 1, 3, 5}) EXPECT_EQ(t.staleTexels()[std::size_t(face)], PixelRect{}) << face;
}

// Place by place the list below is the one before it, which a tracker
// matching by position would call unchanged; by id each object left its
// face for the other's, so both faces are drawn again.
TEST(CaptureTracker, ObjectsSwappingPlacesAndLooksAreStale) {
    CaptureTracker t;
    const TrackedObject before[] = {at(0, {3, 0, 0}, 1), at(1, {0, 0, 3}, 2)};
    t.staleFaces(kSetup, before);
    const TrackedObject after[] = {at(1, {3, 0, 0}, 1), at(0, {0, 0, 3}, 2)};
    EXPECT_EQ(t.staleFaces(kSetup, after), faceBit(0) | faceBit(4));
}

// A model's parts, the other objects and the projectiles each keep an id of
// their own, or two of them would be compared with each other.
TEST(CaptureTracker, IdsOfObjectsPartsAndTransientsAreDistinct) {
    std::set<std::uint64_t> ids;
    std::size_t count = 0;
    for (std::size_t object : {std::size_t(0), std::size_t(1), std::size_t(7), (std::size_t(1) << 31) - 1})
        for (std::uint32_t part : {0u, 1u, 0xffffffffu}) {
            ids.insert(trackedId(object, part));
            ++count;
        }
    for (std::uint64_t serial : {std::uint64_t(0), std::uint64_t(1), std::uint64_t(0xffffffff)}) {
        ids.insert(transientTrackedId(serial));
        ++count;
    }
    EXPECT_EQ(ids.size(), count);
}

} // namespace
} // namespace dimple
