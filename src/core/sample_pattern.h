#pragma once
// Where in a pixel the samples of a supersampled frame fall, as offsets
// from the pixel's centre in pixels (each coordinate in (-0.5, 0.5)).

#include <glm/glm.hpp>

#include <vector>

namespace dimple {

// The sample counts `--samples` and the window's panel offer.
inline constexpr int kSampleCounts[] = {1, 2, 4, 8, 16};
bool isSampleCount(int samples);

// `samples` offsets (one of kSampleCounts), no two in the same column or
// row of an N x N grid over the pixel: a straight edge at any angle near a
// pixel's axes sweeps them one at a time, so its coverage steps through all
// N + 1 levels, where an axis-aligned grid's samples pass it in pairs or
// rows. Their mean is the pixel's centre, so nothing in the frame shifts.
// One sample is the centre itself.
std::vector<glm::vec2> samplePattern(int samples);

} // namespace dimple
