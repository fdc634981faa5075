#pragma once
// The GIF half of prepareClip (clip_writer.h): frames are kept in a
// temporary file until the last has given its colours to the palette.

#include "video/clip_writer.h"

namespace dimple::video {

// GIF delays are whole hundredths of a second, and browsers play any delay
// under 2/100 s as 1/10 s: 50 fps is the fastest a GIF plays as asked.
inline constexpr double kMaxGifFps = 50.0;

// settings.codec is "gif" or empty, settings.crf -1: clip_writer.cpp checks.
Result<std::unique_ptr<ClipWriter>> prepareGif(const ClipSettings& settings);

} // namespace dimple::video
