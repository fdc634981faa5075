#pragma once
// Clips from rendered frames: MP4 (H.264 unless asked otherwise), WebM (VP9)
// and animated GIF, through FFmpeg's libraries. FFmpeg's types stay inside
// src/video/; callers hand over 8-bit RGBA frames.

#include "core/result.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace dimple::video {

enum class Container { Mp4, WebM, Gif };

// By the path's extension, in any case: .mp4, .webm, .gif.
std::optional<Container> containerOf(const std::string& path);

struct ClipSettings {
    std::string path;
    glm::ivec2 size{0};
    double fps = 30.0;
    std::string codec; // an FFmpeg encoder's name; empty: the container's own (libx264, libvpx-vp9, gif)
    int crf = -1;      // -1: the codec's default quality
    // For a live window: an encoder setting that keeps up at the cost of
    // size, and frames handed over as they come, not held to look ahead.
    bool realTime = false;
};

// The GL's rows come bottom first; image files' top first.
enum class RowOrder { TopFirst, BottomFirst };

class ClipWriter {
public:
    virtual ~ClipWriter() = default;
    // One frame of settings.size, RGBA8, at `slot` / fps seconds; slots only
    // grow, and a skipped slot shows the frame before it for longer. The
    // file is created with the first frame.
    virtual Status add(std::span<const std::uint8_t> rgba, RowOrder rows, std::int64_t slot) = 0;
    // Completes the file, so that a player reads every frame added. A
    // writer destroyed unfinished, or failing, removes its partial file,
    // and the error says so.
    virtual Status finish() = 0;
    virtual int framesAdded() const = 0;
};

// Checks the container, the codec (by name, and that the container can hold
// it), the CRF and the size by opening the encoder. Writes nothing.
Result<std::unique_ptr<ClipWriter>> prepareClip(const ClipSettings& settings);

} // namespace dimple::video
