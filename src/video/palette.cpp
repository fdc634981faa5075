#include "video/palette.h"

#include <algorithm>
#include <limits>

namespace dimple::video {

namespace {

constexpr int kCells = 1 << 18;

struct Filled {
    glm::dvec3 mean;
    std::uint64_t count;
    glm::u64vec3 sum;
};

// A run of cells in `filled`, split until there are as many runs as colours.
struct Box {
    std::size_t begin, end;
    std::uint64_t count;
    int axis;     // the channel its colours spread along most
    double width; // how far they spread along it
};

Box measured(const std::vector<Filled>& filled, std::size_t begin, std::size_t end) {
    glm::dvec3 lo(255.0), hi(0.0);
    std::uint64_t count = 0;
    for (std::size_t i = begin; i < end; ++i) {
        lo = glm::min(lo, filled[i].mean);
        hi = glm::max(hi, filled[i].mean);
        count += filled[i].count;
    }
    const glm::dvec3 extent = hi - lo;
    const int axis = extent.r >= extent.g && extent.r >= extent.b ? 0 : extent.g >= extent.b ? 1 : 2;
    return {begin, end, count, axis, extent[axis]};
}

// The box whose pixels stray furthest from one colour: many pixels, widely spread.
double strayOf(const Box& box) { return box.end - box.begin < 2 ? -1.0 : box.width * double(box.count); }

} // namespace

ColourHistogram::ColourHistogram() : cells_(kCells) {}

void ColourHistogram::add(std::span<const std::uint8_t> rgba) {
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        const glm::u8vec3 c{rgba[i], rgba[i + 1], rgba[i + 2]};
        Cell& cell = cells_[std::size_t(cellOf(c))];
        ++cell.count;
        cell.sum += glm::u64vec3(c);
    }
}

Palette ColourHistogram::medianCut(int colours) const {
    std::vector<Filled> filled;
    for (const Cell& cell : cells_)
        if (cell.count > 0) filled.push_back({glm::dvec3(cell.sum) / double(cell.count), cell.count, cell.sum});
    if (filled.empty()) return {};
    std::vector<Box> boxes{measured(filled, 0, filled.size())};
    while (int(boxes.size()) < colours) {
        const auto widest = std::max_element(boxes.begin(), boxes.end(),
                                             [](const Box& a, const Box& b) { return strayOf(a) < strayOf(b); });
        if (strayOf(*widest) < 0.0) break; // every box is one cell
        const Box box = *widest;
        const auto first = filled.begin() + std::ptrdiff_t(box.begin), last = filled.begin() + std::ptrdiff_t(box.end);
        std::sort(first, last,
                  [axis = box.axis](const Filled& a, const Filled& b) { return a.mean[axis] < b.mean[axis]; });
        // At the pixels' median, keeping a cell on each side.
        std::size_t cut = box.begin + 1;
        for (std::uint64_t below = filled[box.begin].count; cut + 1 < box.end && 2 * below < box.count; ++cut)
            below += filled[cut].count;
        *widest = measured(filled, box.begin, cut);
        boxes.push_back(measured(filled, cut, box.end));
    }
    Palette palette;
    for (const Box& box : boxes) {
        glm::u64vec3 sum{0};
        for (std::size_t i = box.begin; i < box.end; ++i) sum += filled[i].sum;
        palette.push_back(glm::u8vec3(glm::round(glm::dvec3(sum) / double(box.count))));
    }
    return palette;
}

PaletteMap::PaletteMap(const Palette& palette) : palette_(palette), answers_(kCells, -1) {}

std::uint8_t PaletteMap::index(glm::u8vec3 colour) {
    std::int16_t& answer = answers_[std::size_t(ColourHistogram::cellOf(colour))];
    if (answer >= 0) return std::uint8_t(answer);
    int best = 0, bestDistance = std::numeric_limits<int>::max();
    for (int i = 0; i < int(palette_.size()); ++i) {
        const glm::ivec3 d = glm::ivec3(palette_[std::size_t(i)]) - glm::ivec3(colour);
        if (const int distance = d.x * d.x + d.y * d.y + d.z * d.z; distance < bestDistance) {
            best = i;
            bestDistance = distance;
        }
    }
    answer = std::int16_t(best);
    return std::uint8_t(best);
}

} // namespace dimple::video
