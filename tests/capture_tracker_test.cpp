#include "core/capture_tracker.h"

#include <gtest/gtest.h>

namespace dimple {
namespace {

const CaptureSetup kSetup{{0, 0, 0}, 0.5f, 256, 1};

TrackedObject at(glm::vec3 p, std::uint64_t look = 7) { return {{p, 0.3f}, look}; }

int faceBit(int face) { return 1 << face; }

TEST(CaptureTracker, FirstFrameRendersEveryFace) {
    CaptureTracker t;
    const TrackedObject objects[] = {at({3, 0, 0})};
    EXPECT_EQ(t.staleFaces(kSetup, objects), CaptureTracker::kAllFaces);
}

TEST(CaptureTracker, StaticSceneRendersNothing) {
    CaptureTracker t;
    const TrackedObject objects[] = {at({3, 0, 0}), at({0, 0, -4})};
    t.staleFaces(kSetup, objects);
    EXPECT_EQ(t.staleFaces(kSetup, objects), 0);
    EXPECT_EQ(t.staleFaces(kSetup, objects), 0);
}

TEST(CaptureTracker, MovingObjectRepaintsOnlyTheFacesItIsSeenIn) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at({3, 0, 0}), at({0, 0, -4})};
    t.staleFaces(kSetup, objects);
    objects[0] = at({3, 0.1f, 0}); // still straight along +X
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(0));
}

TEST(CaptureTracker, ObjectCrossingAFaceEdgeRepaintsBothFaces) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at({3, 0, 1})};
    t.staleFaces(kSetup, objects);
    objects[0] = at({1, 0, 3}); // from the +X face into the +Z face
    const int mask = t.staleFaces(kSetup, objects);
    EXPECT_TRUE(mask & faceBit(0)) << "the face it left still shows it";
    EXPECT_TRUE(mask & faceBit(4)) << "the face it entered does not show it yet";
    EXPECT_FALSE(mask & faceBit(1)) << "-X never saw it";
}

TEST(CaptureTracker, ChangedLookRepaintsWithoutMoving) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at({0, 0, 3}, 1)};
    t.staleFaces(kSetup, objects);
    objects[0].look = 2;
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(4));
}

TEST(CaptureTracker, AppearingAndVanishingObjectsRepaint) {
    CaptureTracker t;
    std::vector<TrackedObject> objects = {at({0, 0, 3})};
    t.staleFaces(kSetup, objects);
    objects.push_back(at({0, -3, 0}));
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(3));
    objects.pop_back();
    EXPECT_EQ(t.staleFaces(kSetup, objects), faceBit(3));
}

TEST(CaptureTracker, MovingMirrorOrNewSkyRepaintsEverything) {
    CaptureTracker t;
    const TrackedObject objects[] = {at({3, 0, 0})};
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
    const TrackedObject objects[] = {at({3, 0, 0})};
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
    std::vector<TrackedObject> objects = {at({0, 0, 4}), at({3, 0, 0})};
    t.staleFaces(kSetup, objects);
    objects[0] = at({0.4f, 0.2f, 4});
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

} // namespace
} // namespace dimple
