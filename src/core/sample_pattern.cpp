#include "core/sample_pattern.h"

#include <algorithm>
#include <stdexcept>

namespace dimple {

namespace {

int reversedBits(int value, int bits) {
    int reversed = 0;
    for (int b = 0; b < bits; ++b) reversed |= ((value >> b) & 1) << (bits - 1 - b);
    return reversed;
}

} // namespace

bool isSampleCount(int samples) { return std::ranges::find(kSampleCounts, samples) != std::end(kSampleCounts); }

std::vector<glm::vec2> samplePattern(int samples) {
    if (!isSampleCount(samples)) throw std::invalid_argument("not a sample count");
    int bits = 0;
    while ((1 << bits) < samples) ++bits;
    // Hammersley's points (column i, row i's bits reversed), rows turned
    // half the pixel round: for four this is the rotated grid, whose
    // nearest two samples are as far apart as four can be while no two share
    // a row or column; without the turn the first and last sit on one diagonal.
    std::vector<glm::vec2> offsets;
    for (int i = 0; i < samples; ++i) {
        const int row = (reversedBits(i, bits) + samples / 2) % samples;
        offsets.push_back((glm::vec2(float(i), float(row)) + 0.5f) / float(samples) - 0.5f);
    }
    return offsets;
}

} // namespace dimple
