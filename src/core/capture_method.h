#pragma once
// How the capture draws the cube faces it renders again: one pass per face,
// or all their objects in one layered pass (gl_Layer from the vertex
// shader). Which is faster depends on the driver: the layered pass saves
// draw calls and state changes, which a GPU's CPU side pays for; llvmpipe
// is bound by the pixels it shades, which are the same either way, and it
// transforms every object once per face drawn instead of once per face that
// sees it. So `auto` does not guess: it times both on the captures the
// renderer makes anyway and keeps the faster.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace dimple {

enum class CaptureMethod { Faces, Layered };

std::string_view captureMethodName(CaptureMethod method); // "faces", "layered"

class CaptureMethodChooser {
public:
    // Each method's first captures are not counted (shader compiles, which
    // llvmpipe repeats for each new state it meets, and first-use
    // allocations), then this many of each, alternating.
    static constexpr int kUncounted = 2;
    static constexpr int kSamples = 5;

    // nullopt: auto.
    explicit CaptureMethodChooser(std::optional<CaptureMethod> fixed = std::nullopt);

    // The method the next capture uses.
    CaptureMethod next() const;
    // Whether the next capture is timed for the choice.
    bool measuring() const { return !chosen_; }
    // A measured capture: milliseconds per whole face's worth of texels it
    // drew, as captures draw varying numbers of faces and parts of faces.
    void record(CaptureMethod method, double msPerFace);
    // Decided, by measurement or by being told.
    std::optional<CaptureMethod> chosen() const { return chosen_; }
    // Each method's median, milliseconds per face, once decided by measurement.
    std::optional<std::array<double, 2>> measuredMsPerFace() const;

private:
    std::optional<CaptureMethod> chosen_;
    std::array<std::vector<double>, 2> samples_;
    std::array<int, 2> seen_{};
};

} // namespace dimple
