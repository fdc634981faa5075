#include "app/settings.h"

#include "app/xdg_dirs.h"
#include "core/read_file.h"
#include "core/sample_pattern.h"

#include "core/atomic_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <cstdlib>
#include <filesystem>

namespace dimple::app {

namespace {

using nlohmann::json;

// A settings file is a few hundred bytes; a large one is not ours.
constexpr std::uintmax_t kMaxSettingsBytes = 1 << 16;

json pair(glm::ivec2 v) { return json::array({v.x, v.y}); }

// The JSON library writes a float as the double it widens to, 0.04f as
// 0.03999999910593033; the double nearest the float's shortest decimal is
// written as that decimal, and reads back as the same float.
double shortest(float v) {
    const std::string text = fmt::format("{}", v);
    double out = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), out);
    return out;
}

std::optional<glm::ivec2> pairOf(const json& j, const char* key) {
    if (!j.contains(key)) return std::nullopt;
    const json& v = j.at(key);
    return glm::ivec2(v.at(0).get<int>(), v.at(1).get<int>());
}

StoredSettings fromJson(const json& j) {
    StoredSettings s;
    s.panelOpen = j.value("panel_open", s.panelOpen);
    s.craterSize.radiusM = j.value("crater_radius", s.craterSize.radiusM);
    s.craterSize.depthM = j.value("crater_depth", s.craterSize.depthM);
    if (!(s.craterSize.radiusM > 0.0f && s.craterSize.depthM > 0.0f))
        throw std::invalid_argument("crater_radius and crater_depth must be positive");
    s.samples = j.value("samples", s.samples);
    if (!isSampleCount(s.samples)) throw std::invalid_argument("samples must be 1, 2, 4, 8 or 16");
    s.windowSize = pairOf(j, "window_size");
    if (s.windowSize && (s.windowSize->x <= 0 || s.windowSize->y <= 0))
        throw std::invalid_argument("window_size must be positive");
    s.windowPos = pairOf(j, "window_pos");
    s.lastNormalMap = j.value("last_normal_map", s.lastNormalMap);
    s.lastScene = j.value("last_scene", s.lastScene);
    return s;
}

} // namespace

std::string settingsFilePath() {
    const std::string dir = xdgDirectory("XDG_CONFIG_HOME", ".config");
    return dir.empty() ? dir : dir + "/settings.json";
}

Result<StoredSettings> readSettings(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return StoredSettings{};
    const auto bytes = readWholeFile(path, kMaxSettingsBytes);
    if (!bytes) return bytes.error();
    try {
        return fromJson(json::parse(bytes->begin(), bytes->end()));
    } catch (const std::exception& e) {
        // The JSON library's texts lead with their own "[json.exception...]" tag.
        const std::string_view what = e.what();
        const auto tag = what.find("] ");
        return Error{fmt::format("{}: not valid settings: {}", path,
                                 tag == std::string_view::npos ? what : what.substr(tag + 2))};
    }
}

Status writeSettings(const std::string& path, const StoredSettings& s) {
    json j = {{"panel_open", s.panelOpen},
              {"crater_radius", shortest(s.craterSize.radiusM)},
              {"crater_depth", shortest(s.craterSize.depthM)},
              {"samples", s.samples},
              {"last_normal_map", s.lastNormalMap},
              {"last_scene", s.lastScene}};
    if (s.windowSize) j["window_size"] = pair(*s.windowSize);
    if (s.windowPos) j["window_pos"] = pair(*s.windowPos);
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    if (ec) return Error{fmt::format("{}: cannot save: {}", path, ec.message())};
    const std::string text = j.dump(2) + "\n";
    return writeFileAtomic(path, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

} // namespace dimple::app
