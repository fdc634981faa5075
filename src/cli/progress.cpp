#include "cli/progress.h"

#include <fmt/format.h>

#include <cstdio>

namespace dimple::cli {

namespace {

// Often enough to look alive, seldom enough that a terminal is not the bottleneck.
constexpr std::chrono::milliseconds kRedrawEvery{200};

std::string minutesAndSeconds(double s) {
    const long whole = long(s + 0.5);
    return fmt::format("{}:{:02d}", whole / 60, whole % 60);
}

} // namespace

Progress::Progress(int frames, bool shown) : frames_(frames), shown_(shown) {}

void Progress::frameDone(int done) {
    if (!shown_) return;
    const Clock::time_point now = Clock::now();
    if (done < frames_ && now - lastDrawn_ < kRedrawEvery) return;
    lastDrawn_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const std::string left = rate > 0.0 ? minutesAndSeconds((frames_ - done) / rate) : "?";
    // \r and the erase-to-end (ESC [K): the line is rewritten in place.
    std::fprintf(stderr, "\rdimple: frame %d of %d, %.1f fps, %s left\x1b[K", done, frames_, rate, left.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void Progress::end() {
    if (!drawn_) return;
    std::fputc('\n', stderr);
    drawn_ = false;
}

} // namespace dimple::cli
