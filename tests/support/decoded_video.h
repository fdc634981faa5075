#pragma once
// A clip read back as a player reads it, with FFmpeg's own demuxer and
// decoder (not dimple's writer), for the tests of `render --frames` and of
// the window's recording: what it holds, and every frame as RGB.

#include "core/result.h"
#include "support/image_compare.h"

#include <string>
#include <vector>

namespace dimple::test {

struct DecodedVideo {
    std::string codec; // FFmpeg's name for it: "h264", "vp9", "gif"
    int width = 0, height = 0;
    double fps = 0.0;       // the stream's average rate, as the container states it
    double durationS = 0.0; // the container's, 0 when it states none
    std::vector<RgbImage> frames;
};

// Every frame, converted to 8-bit RGB with the matrix and range the stream is tagged with.
Result<DecodedVideo> decodeVideo(const std::string& path);

// Peak signal-to-noise ratio over every channel of every pixel, in dB: how
// far a lossy codec's frame is from what went in. Infinity for equal images.
double psnrDb(const RgbImage& a, const RgbImage& b);

} // namespace dimple::test
