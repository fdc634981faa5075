#include "core/capture_method.h"

#include <gtest/gtest.h>

namespace dimple {
namespace {

// Feeds the chooser what it asks for: each capture of a method takes that
// method's time per face, except its first ones, which also pay for compiles.
CaptureMethodChooser measure(double facesMs, double layeredMs) {
    CaptureMethodChooser chooser;
    for (int capture = 0; capture < 100 && chooser.measuring(); ++capture) {
        const CaptureMethod m = chooser.next();
        const bool first = capture < 2 * CaptureMethodChooser::kUncounted;
        chooser.record(m, (m == CaptureMethod::Faces ? facesMs : layeredMs) + (first ? 50.0 : 0.0));
    }
    return chooser;
}

TEST(CaptureMethod, AutoKeepsTheFasterMethod) {
    EXPECT_EQ(measure(1.0, 0.6).chosen(), CaptureMethod::Layered);
    EXPECT_EQ(measure(0.6, 1.0).chosen(), CaptureMethod::Faces);
}

TEST(CaptureMethod, AutoAlternatesAndDecidesAfterTheCountedSamples) {
    CaptureMethodChooser chooser;
    for (int i = 0; i < 2 * (CaptureMethodChooser::kUncounted + CaptureMethodChooser::kSamples); ++i) {
        ASSERT_TRUE(chooser.measuring()) << "capture " << i;
        const CaptureMethod expected = i % 2 == 0 ? CaptureMethod::Faces : CaptureMethod::Layered;
        EXPECT_EQ(chooser.next(), expected) << "capture " << i;
        chooser.record(expected, expected == CaptureMethod::Faces ? 2.0 : 1.0);
    }
    EXPECT_FALSE(chooser.measuring());
    ASSERT_TRUE(chooser.measuredMsPerFace());
    EXPECT_EQ((*chooser.measuredMsPerFace())[0], 2.0);
    EXPECT_EQ((*chooser.measuredMsPerFace())[1], 1.0);
}

// The first captures of each are not counted: slow first layered captures
// (its shaders compiled then) must not decide against it.
TEST(CaptureMethod, FirstCapturesOfEachAreNotCounted) {
    CaptureMethodChooser chooser;
    for (int i = 0; i < CaptureMethodChooser::kUncounted; ++i) {
        chooser.record(CaptureMethod::Faces, 1.0);
        chooser.record(CaptureMethod::Layered, 1000.0);
    }
    while (chooser.measuring()) {
        const CaptureMethod m = chooser.next();
        chooser.record(m, m == CaptureMethod::Faces ? 1.0 : 0.5);
    }
    EXPECT_EQ(chooser.chosen(), CaptureMethod::Layered);
}

TEST(CaptureMethod, ATieKeepsOnePassPerFace) { EXPECT_EQ(measure(1.0, 1.0).chosen(), CaptureMethod::Faces); }

TEST(CaptureMethod, AFixedMethodIsNeverMeasured) {
    CaptureMethodChooser chooser(CaptureMethod::Layered);
    EXPECT_FALSE(chooser.measuring());
    chooser.record(CaptureMethod::Faces, 0.001);
    EXPECT_EQ(chooser.next(), CaptureMethod::Layered);
    EXPECT_FALSE(chooser.measuredMsPerFace());
}

} // namespace
} // namespace dimple
