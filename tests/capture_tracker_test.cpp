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

} // namespace
} // namespace dimple
