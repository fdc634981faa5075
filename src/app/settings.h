#pragma once
// What the window remembers between runs, in
// $XDG_CONFIG_HOME/dimple/settings.json (~/.config/dimple/ without it):
// whether the panel was open, the crater size, the anti-aliasing, the
// window's size and place, and the files last loaded. Command-line flags win over what is stored.

#include "app/surface_editor.h"
#include "core/result.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace dimple::app {

struct StoredSettings {
    bool panelOpen = false;
    CraterSize craterSize;
    // Supersampling, one of kSampleCounts: 4 by default, where the mirror's
    // speckles fall to the exact trace's (README, Anti-aliasing).
    int samples = 4;
    std::optional<glm::ivec2> windowSize;
    std::optional<glm::ivec2> windowPos;
    std::string lastNormalMap;
    std::string lastScene;
};

// Empty when neither XDG_CONFIG_HOME nor HOME says where.
std::string settingsFilePath();

// An absent file gives the defaults; an unreadable or malformed one an
// error that names it. Fields it lacks keep their defaults.
Result<StoredSettings> readSettings(const std::string& path);

// Creates the directory if needed; the file is replaced atomically.
Status writeSettings(const std::string& path, const StoredSettings& settings);

} // namespace dimple::app
