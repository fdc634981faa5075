#pragma once
// A GIF's 256 colours, made from the clip's own frames by median cut: the
// colour cube is split where the pixels are, so a clip of a grey sky and an
// orange box spends its entries on greys and oranges. Pure CPU; FFmpeg only
// encodes the indexed frames (gif_writer.cpp).

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace dimple::video {

using Palette = std::vector<glm::u8vec3>; // at most 256 entries

// Pixels counted by 6-bit-per-channel cell, each cell keeping the sum of its
// colours, so that a colour alone in its cell comes back exactly.
class ColourHistogram {
public:
    ColourHistogram();
    // RGBA8; alpha is ignored.
    void add(std::span<const std::uint8_t> rgba);
    // Up to `colours` entries; fewer when the pixels have fewer cells.
    Palette medianCut(int colours) const;

    struct Cell {
        std::uint64_t count = 0;
        glm::u64vec3 sum{0};
    };
    static int cellOf(glm::u8vec3 c) { return (c.r >> 2) << 12 | (c.g >> 2) << 6 | (c.b >> 2); }

private:
    std::vector<Cell> cells_;
};

// Each pixel to its nearest entry, by cell: a cell's pixels share one
// answer, found once. No dithering: a dither's noise differs from frame to
// frame, making still areas crawl, and costs the GIF's compression.
class PaletteMap {
public:
    explicit PaletteMap(const Palette& palette);
    std::uint8_t index(glm::u8vec3 colour);

private:
    Palette palette_;
    std::vector<std::int16_t> answers_; // per cell; -1: not yet asked
};

} // namespace dimple::video
