#pragma once
// KHR_debug output routed to the log. Tests install it with failOnError so a
// GL error anywhere fails the test that caused it.

#include <string>
#include <vector>

namespace dimple::gl {

struct DebugOptions {
    bool logNotifications = false;
};

// Needs a current context created with the debug flag for synchronous output.
void installDebugOutput(const DebugOptions& options = {});

// GL errors (type GL_DEBUG_TYPE_ERROR) reported since the last call; clears them.
std::vector<std::string> takeDebugErrors();

} // namespace dimple::gl
