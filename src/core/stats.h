#pragma once
// Summaries of timing samples, shared by the bench's report and the
// capture-method trial.

#include <algorithm>
#include <vector>

namespace dimple {

// Linear between the two nearest ranks; 0 for no samples.
inline double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double index = p * double(values.size() - 1);
    const auto lo = std::size_t(index);
    const auto hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (index - double(lo));
}

inline double mean(const std::vector<double>& values) {
    double sum = 0.0;
    for (double v : values) sum += v;
    return values.empty() ? 0.0 : sum / double(values.size());
}

} // namespace dimple
