#include "gl/object.h"

#include <atomic>

namespace dimple::gl {

namespace {
std::atomic<int> live{0};
}

int liveObjectCount() { return live.load(); }

namespace detail {
void countCreated() { ++live; }
void countDeleted() { --live; }
} // namespace detail

} // namespace dimple::gl
