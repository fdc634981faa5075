#pragma once
// Where the XDG base-directory spec puts dimple's files: $VAR/dimple, else
// $HOME/FALLBACK/dimple; empty when neither is set. The settings live in the
// config directory, autosaves in the state directory.

#include <cstdlib>
#include <string>

namespace dimple::app {

inline std::string xdgDirectory(const char* variable, const char* homeFallback) {
    const char* base = std::getenv(variable);
    if (base && *base) return std::string(base) + "/dimple";
    const char* home = std::getenv("HOME");
    if (home && *home) return std::string(home) + "/" + homeFallback + "/dimple";
    return {};
}

} // namespace dimple::app
