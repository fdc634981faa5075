#include "cli/interrupt.h"

namespace dimple::cli {

namespace {

volatile std::sig_atomic_t interrupted = 0;

// A second Ctrl+C is someone who will not wait for the file to be finished:
// it ends the process as SIGINT always did.
void onInterrupt(int signal) {
    if (interrupted) {
        std::signal(signal, SIG_DFL);
        std::raise(signal);
    }
    interrupted = 1;
}

} // namespace

InterruptCatcher::InterruptCatcher() {
    interrupted = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    // A write the signal lands in carries on, rather than failing the file with EINTR.
    action.sa_flags = SA_RESTART;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_);
}

InterruptCatcher::~InterruptCatcher() { sigaction(SIGINT, &previous_, nullptr); }

bool InterruptCatcher::requested() const { return interrupted != 0; }

} // namespace dimple::cli
