#include "core/spelling.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace dimple {

// Optimal string alignment distance, three rows at a time.
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
    std::iota(previous.begin(), previous.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitute});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                current[j] = std::min(current[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::optional<std::string_view> closestMatch(std::string_view typed, std::span<const std::string_view> known) {
    std::optional<std::string_view> best;
    std::size_t bestDistance = 0;
    for (const std::string_view word : known) {
        // A third of the known word's letters may be wrong, and at least one:
        // two slips in "radius", one in "sky". Past that a suggestion is a
        // guess ("speed" is not "period_s"), and a person reads a wrong guess
        // as the program's word for what they meant.
        const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
        const std::size_t d = editDistance(typed, word);
        // Not all of a short word either: "x" is no slip for "y".
        if (d <= allowed && d < typed.size() && (!best || d < bestDistance)) {
            best = word;
            bestDistance = d;
        }
    }
    return best;
}

} // namespace dimple
