#pragma once
// Whether GL_TIME_ELAPSED queries can stand in for glFinish fences as the
// clock of each pass. On a GPU they measure its own time without stalling
// the pipeline between passes. llvmpipe's do not: fenced, they report a
// fraction of the pass; unfenced, work runs when the driver flushes and its
// time lands in whichever query is open then (a 3 ms mirror pass read 31).
// So the queries, taken without fences, are believed only if every pass
// they time agrees with its fenced time: at least a tenth of it and at most
// half again as much. Passes below minMs in the fenced figures (ones that
// did not run) are not compared.

#include <cstddef>
#include <span>

namespace dimple {

inline bool timerQueriesBelievable(std::span<const double> queriedMs, std::span<const double> fencedMs,
                                   double minMs = 0.05) {
    if (queriedMs.size() != fencedMs.size()) return false;
    bool compared = false;
    for (std::size_t i = 0; i < fencedMs.size(); ++i) {
        if (!(fencedMs[i] >= minMs)) continue;
        compared = true;
        if (!(queriedMs[i] >= 0.1 * fencedMs[i] && queriedMs[i] <= 1.5 * fencedMs[i])) return false;
    }
    return compared;
}

} // namespace dimple
