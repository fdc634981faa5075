// The window's encoder thread (video/clip_recorder.h): a frame offered
// while every buffer waits for the encoder is dropped and counted, never
// queued without bound, and the clip holds exactly the frames taken.

#include "support/decoded_video.h"
#include "support/temp_dir.h"
#include "video/clip_recorder.h"

#include <gtest/gtest.h>

namespace dimple::video {
namespace {

TEST(ClipRecorder, FramesPastItsBuffersAreDroppedAndTheRestPlay) {
    const test::TempDir dir;
    const std::string path = dir.file("clip.mp4");
    const glm::ivec2 size{640, 360};
    // One buffer, offered 40 frames as fast as a loop goes: the encoder,
    // a few milliseconds a frame, cannot take each before the next.
    auto recorder =
        ClipRecorder::start({.path = path, .size = size, .fps = 30.0, .codec = {}, .crf = -1, .realTime = true}, 1);
    ASSERT_TRUE(recorder) << recorder.error().message;
    EXPECT_EQ((*recorder)->bufferBytes(), std::size_t(size.x) * size.y * 4);
    std::vector<std::uint8_t> rgba(std::size_t(size.x) * size.y * 4);
    constexpr int kOffered = 40;
    int taken = 0;
    for (int slot = 0; slot < kOffered; ++slot) {
        for (std::size_t i = 0; i < rgba.size(); i += 4) rgba[i] = std::uint8_t(slot * 6); // a red ramp in time
        taken += (*recorder)->offer(rgba, RowOrder::TopFirst, slot);
    }
    ASSERT_TRUE((*recorder)->stop());
    EXPECT_EQ(taken + (*recorder)->dropped(), kOffered);
    EXPECT_GT((*recorder)->dropped(), 0);
    auto video = test::decodeVideo(path);
    ASSERT_TRUE(video) << video.error().message;
    EXPECT_EQ(int(video->frames.size()), taken);
}

} // namespace
} // namespace dimple::video
