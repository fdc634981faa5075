#pragma once
// F9: the window's frames recorded to dimple-YYYYMMDD-HHMMSS.mp4 in the
// current directory, at the window's size, at a fixed rate of the window's
// clock. The scene is read back as drawn, before the crosshair, panel,
// help, notes and the recording's own dot go over it.
//
// 30 frames a second: a window that draws faster gives each slot of the
// clip its newest frame, one that draws slower holds a frame for as many
// slots as it took, so the clip plays in the time it was recorded either
// way. 30 rather than 60 halves what the encoder must keep up with, which
// decides whether frames are dropped, and is the rate screen recordings
// and video sites expect.

#include "core/result.h"
#include "gl/pixel_readback.h"
#include "video/clip_recorder.h"

#include <memory>
#include <string>

namespace dimple::app {

inline constexpr double kRecordingFps = 30.0;
// Frames waiting for the encoder; past these, frames are dropped. Eight
// ride out a quarter of a second of the encoder being slow (a burst of
// detail, the disk), and bound the memory: 8 x width x height x 4 bytes,
// 29.5 MB at 1280x720, besides the 3 readback buffers on the GPU side.
inline constexpr int kRecordingBuffers = 8;

class WindowRecording {
public:
    // The clip's size is the window's, less a column or row to make each
    // side even, as 4:2:0 video needs.
    static Result<std::unique_ptr<WindowRecording>> start(glm::ivec2 windowSize, double nowS);

    // The scene is drawn in `framebuffer` and nothing is over it yet: read
    // back when a slot of the fixed rate has come round.
    void frameDrawn(GLuint framebuffer, double nowS);

    struct Summary {
        std::string path;
        int frames = 0;  // in the clip
        int dropped = 0; // for the encoder's falling behind
        double seconds = 0.0;
    };
    // Waits for the copies in flight and the encoder's queue, and finishes the file.
    Result<Summary> stop();

    bool failed() const { return recorder_->failed(); }
    const std::string& path() const { return path_; }
    glm::ivec2 windowSize() const { return windowSize_; }
    double elapsedS(double nowS) const { return nowS - startS_; }
    int dropped() const { return recorder_->dropped(); }

private:
    WindowRecording(std::string path, glm::ivec2 windowSize, glm::ivec2 clipSize, double nowS,
                    std::unique_ptr<video::ClipRecorder> recorder);
    void hand(std::span<const std::uint8_t> rgba, std::int64_t slot);

    std::string path_;
    glm::ivec2 windowSize_;
    double startS_;
    std::unique_ptr<video::ClipRecorder> recorder_;
    gl::PixelReadback readback_;
    std::int64_t lastSlot_ = -1;
    int frames_ = 0;
};

} // namespace dimple::app
