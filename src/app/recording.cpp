#include "app/recording.h"

#include "app/screenshot.h"

#include <cmath>

namespace dimple::app {

Result<std::unique_ptr<WindowRecording>> WindowRecording::start(glm::ivec2 windowSize, double nowS) {
    const glm::ivec2 clipSize = windowSize / 2 * 2;
    const std::string path = screenshotFileName(".mp4");
    if (clipSize.x < 2 || clipSize.y < 2) return Error{path + ": the window is too small to record"};
    auto recorder = video::ClipRecorder::start(
        {.path = path, .size = clipSize, .fps = kRecordingFps, .codec = {}, .crf = -1, .realTime = true},
        kRecordingBuffers);
    if (!recorder) return recorder.error();
    return std::unique_ptr<WindowRecording>(
        new WindowRecording(path, windowSize, clipSize, nowS, std::move(recorder).value()));
}

WindowRecording::WindowRecording(std::string path, glm::ivec2 windowSize, glm::ivec2 clipSize, double nowS,
                                 std::unique_ptr<video::ClipRecorder> recorder)
    : path_(std::move(path)), windowSize_(windowSize), startS_(nowS), recorder_(std::move(recorder)),
      readback_(clipSize) {}

void WindowRecording::hand(std::span<const std::uint8_t> rgba, std::int64_t slot) {
    if (recorder_->offer(rgba, video::RowOrder::BottomFirst, slot)) ++frames_;
}

void WindowRecording::frameDrawn(GLuint framebuffer, double nowS) {
    const auto take = [this](std::span<const std::uint8_t> rgba, std::int64_t slot) { hand(rgba, slot); };
    readback_.collect(take, false);
    const auto slot = std::int64_t(std::floor(elapsedS(nowS) * kRecordingFps));
    if (slot <= lastSlot_) return;
    lastSlot_ = slot;
    readback_.start(framebuffer, slot, take);
}

Result<WindowRecording::Summary> WindowRecording::stop() {
    readback_.collect([this](std::span<const std::uint8_t> rgba, std::int64_t slot) { hand(rgba, slot); }, true);
    if (auto finished = recorder_->stop(); !finished) return finished.error();
    return Summary{path_, frames_, recorder_->dropped(), double(lastSlot_ + 1) / kRecordingFps};
}

} // namespace dimple::app
