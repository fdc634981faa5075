#pragma once
// Ctrl+C while frames render: the run stops after the frame it is on and
// finishes its file, which then plays, rather than dying with a clip that
// has no index; a second Ctrl+C ends it at once. Only while an
// InterruptCatcher lives; after it, SIGINT is what it was.

#include <csignal>

namespace dimple::cli {

class InterruptCatcher {
public:
    InterruptCatcher();
    ~InterruptCatcher();
    InterruptCatcher(const InterruptCatcher&) = delete;
    InterruptCatcher& operator=(const InterruptCatcher&) = delete;

    bool requested() const;

private:
    struct sigaction previous_ {};
};

} // namespace dimple::cli
