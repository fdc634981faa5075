#pragma once
// Milliseconds the GL takes to do some work, measured between glFinish
// fences with a steady clock: the one honest clock on llvmpipe, whose
// timer queries report almost nothing. The fences stall the pipeline, so
// callers time only when someone reads the figure.

#include <epoxy/gl.h>

#include <chrono>

namespace dimple::gl {

template <typename Work> double fencedMs(Work&& work) {
    glFinish();
    const auto start = std::chrono::steady_clock::now();
    work();
    glFinish();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace dimple::gl
