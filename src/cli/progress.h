#pragma once
// The line a long render keeps up to date on a terminal: frames done, their
// rate, and the time left at that rate. On anything but a terminal it would
// be noise in a log, so it is shown only there.

#include <chrono>

namespace dimple::cli {

class Progress {
public:
    // shown: stderr is a terminal and --quiet was not given.
    Progress(int frames, bool shown);
    ~Progress() { end(); }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void frameDone(int done);
    // Ends the line, so that what is printed next starts on its own.
    void end();

private:
    using Clock = std::chrono::steady_clock;
    int frames_;
    bool shown_;
    bool drawn_ = false;
    Clock::time_point start_ = Clock::now(), lastDrawn_{};
};

} // namespace dimple::cli
