#include "core/capture_method.h"

#include "core/stats.h"

namespace dimple {

namespace {

std::size_t index(CaptureMethod m) { return m == CaptureMethod::Faces ? 0 : 1; }

} // namespace

std::string_view captureMethodName(CaptureMethod method) {
    return method == CaptureMethod::Faces ? "faces" : "layered";
}

CaptureMethodChooser::CaptureMethodChooser(std::optional<CaptureMethod> fixed) : chosen_(fixed) {}

CaptureMethod CaptureMethodChooser::next() const {
    if (chosen_) return *chosen_;
    // The one seen less often, so the two alternate and see the same scene.
    return seen_[1] < seen_[0] ? CaptureMethod::Layered : CaptureMethod::Faces;
}

void CaptureMethodChooser::record(CaptureMethod method, double msPerFace) {
    if (chosen_) return;
    const std::size_t i = index(method);
    if (seen_[i]++ >= kUncounted) samples_[i].push_back(msPerFace);
    if (samples_[0].size() < kSamples || samples_[1].size() < kSamples) return;
    // A tie keeps one pass per face, the path every GL has.
    chosen_ =
        percentile(samples_[1], 0.5) < percentile(samples_[0], 0.5) ? CaptureMethod::Layered : CaptureMethod::Faces;
}

std::optional<std::array<double, 2>> CaptureMethodChooser::measuredMsPerFace() const {
    if (samples_[0].size() < kSamples || samples_[1].size() < kSamples) return std::nullopt;
    return std::array<double, 2>{percentile(samples_[0], 0.5), percentile(samples_[1], 0.5)};
}

} // namespace dimple
