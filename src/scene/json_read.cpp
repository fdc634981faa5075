#include "scene/json_read.h"

#include "core/spelling.h"

#include <cmath>
#include <limits>
#include <span>

namespace dimple::json_read {

void fail(const std::string& path, const std::string& what) {
    throw Invalid{path.empty() ? what : fmt::format("{}: {}", path, what)};
}

std::string describe(const json& v) {
    switch (v.type()) {
    case json::value_t::string: {
        std::string s = v.get<std::string>();
        if (s.size() > 32) {
            std::size_t cut = 32;
            while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut; // not inside a UTF-8 char
            s = s.substr(0, cut) + "...";
        }
        return json(s).dump();
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return fmt::format("{}", v.get<double>());
    case json::value_t::array: return fmt::format("an array of {}", v.size());
    case json::value_t::object: return "an object";
    default: return v.dump(); // true, false, null
    }
}

std::string show(glm::vec3 v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); }

void requireNonZero(glm::vec3 v, const std::string& path) {
    if (v == glm::vec3(0.0f)) fail(path, "must not be zero, got " + show(v));
}

glm::vec3 readScale(const json& v, const std::string& path) {
    if (v.is_number()) return glm::vec3(readNumber(v, path, positive));
    if (v.is_array()) return readVector<3>(v, path, positive);
    fail(path, "expected a number or an array of 3 numbers, got " + describe(v));
}

float readNumber(const json& v, const std::string& path, NumberRule rule) {
    if (!v.is_number()) fail(path, "expected a number, got " + describe(v));
    const double x = v.get<double>();
    // A finite double can still overflow the float the scene stores.
    if (!std::isfinite(x)) fail(path, fmt::format("must be a finite number, got {}", x));
    if (std::abs(x) > std::numeric_limits<float>::max())
        fail(path, fmt::format("{} is past the largest number a scene holds ({:g})", x,
                               double(std::numeric_limits<float>::max())));
    const auto f = static_cast<float>(x);
    if (const char* wrong = rule(f)) fail(path, fmt::format("{}, got {}", wrong, x));
    return f;
}

Fields::Fields(const json& object, std::string path, std::initializer_list<std::string_view> known,
               std::string_view owner)
    : object_(object), path_(std::move(path)) {
    if (!object.is_object()) fail(path_, "expected an object, got " + describe(object));
    const std::span<const std::string_view> keys(known.begin(), known.size());
    for (const auto& item : object.items()) {
        if (std::find(keys.begin(), keys.end(), item.key()) != keys.end()) continue;
        const auto near = closestMatch(item.key(), keys);
        fail(path_, fmt::format("unknown key {}{}{}", json(item.key()).dump(), owner,
                                near ? fmt::format(" (did you mean {}?)", json(std::string(*near)).dump()) : ""));
    }
}

const json* Fields::find(std::string_view key) const {
    const auto it = object_.find(std::string(key));
    return it == object_.end() ? nullptr : &*it;
}

void Fields::read(std::string_view key, bool& out) const {
    if (const json* v = find(key)) {
        if (!v->is_boolean()) fail(path(key), "expected true or false, got " + describe(*v));
        out = v->get<bool>();
    }
}

} // namespace dimple::json_read
