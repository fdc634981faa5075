#include "gl/debug.h"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <cstdio>
#include <mutex>

namespace dimple::gl {

namespace {

std::mutex errorsMutex;
std::vector<std::string> errors;
DebugOptions active;

void GLAPIENTRY onMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length, const GLchar* message,
                          const void*) {
    (void)source;
    const std::string text(message, length < 0 ? std::char_traits<char>::length(message) : std::size_t(length));
    if (type == GL_DEBUG_TYPE_ERROR) {
        std::lock_guard lock(errorsMutex);
        errors.push_back(text);
    }
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION && !active.logNotifications) return;
    std::fprintf(stderr, "dimple: gl: [%u] %s\n", id, text.c_str());
}

} // namespace

void installDebugOutput(const DebugOptions& options) {
    active = options;
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous, so the message arrives inside the call that caused it.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onMessage, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

std::vector<std::string> takeDebugErrors() {
    std::lock_guard lock(errorsMutex);
    std::vector<std::string> out;
    out.swap(errors);
    // Errors the debug callback missed (no debug context) still show here.
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
        out.push_back(fmt::format("glGetError 0x{:04x}", e));
    return out;
}

} // namespace dimple::gl
