#pragma once
// Reading values out of a JSON document against rules, for the scene reader.
// A value that breaks one throws json_read::Invalid with "json.path: what is
// wrong"; the reader catches it once at the top.

#include "scene/json_document.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <initializer_list>
#include <string>
#include <string_view>

namespace dimple::json_read {

using json = nlohmann::json;

// Thrown while reading and caught once by the reader: threading a Result
// through every field read would bury the rules under plumbing.
struct Invalid {
    std::string message;
};

[[noreturn]] void fail(const std::string& path, const std::string& what);

// What the person wrote, short enough for a one-line message.
std::string describe(const json& v);
std::string show(glm::vec3 v);

// A rule says what is wrong with a value, or nullptr when it is fine.
using NumberRule = const char* (*)(float);
constexpr NumberRule anyValue = [](float) -> const char* { return nullptr; };
constexpr NumberRule positive = [](float x) -> const char* { return x > 0 ? nullptr : "must be > 0"; };
constexpr NumberRule nonNegative = [](float x) -> const char* { return x >= 0 ? nullptr : "must be >= 0"; };
constexpr NumberRule nonZero = [](float x) -> const char* { return x != 0 ? nullptr : "must not be 0"; };
constexpr NumberRule unitRange = [](float x) -> const char* {
    return x >= 0 && x <= 1 ? nullptr : "must be in [0, 1]";
};
constexpr NumberRule fovRange = [](float x) -> const char* {
    return x > 0 && x < 180 ? nullptr : "must be in (0, 180)";
};

void requireNonZero(glm::vec3 v, const std::string& path);

float readNumber(const json& v, const std::string& path, NumberRule rule);

template <glm::length_t N> glm::vec<N, float> readVector(const json& v, const std::string& path, NumberRule rule) {
    if (!v.is_array() || v.size() != N)
        fail(path, fmt::format("expected an array of {} numbers, got {}", N, describe(v)));
    glm::vec<N, float> out;
    for (glm::length_t i = 0; i < N; ++i) out[i] = readNumber(v[i], jsonElement(path, i), rule);
    return out;
}

// A "scale": one positive number for all three axes, or three.
glm::vec3 readScale(const json& v, const std::string& path);

// One JSON object whose keys must all be ones the reader knows; an unknown
// one is named with the known key nearest to it, when one is near.
class Fields {
public:
    // `owner` ends the unknown-key message: " for a box".
    Fields(const json& object, std::string path, std::initializer_list<std::string_view> known,
           std::string_view owner = "");

    const json* find(std::string_view key) const;
    std::string path(std::string_view key) const { return jsonChild(path_, key); }

    void read(std::string_view key, float& out, NumberRule rule) const {
        if (const json* v = find(key)) out = readNumber(*v, path(key), rule);
    }
    template <glm::length_t N> void read(std::string_view key, glm::vec<N, float>& out, NumberRule rule) const {
        if (const json* v = find(key)) out = readVector<N>(*v, path(key), rule);
    }
    void read(std::string_view key, bool& out) const;

private:
    const json& object_;
    std::string path_;
};

} // namespace dimple::json_read
