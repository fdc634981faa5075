#include "scene/scene_json.h"

#include "core/read_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <optional>
#include <vector>

namespace dimple {
namespace {

using json = nlohmann::json;

std::string child(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string element(const std::string& path, std::size_t index) { return fmt::format("{}[{}]", path, index); }

// ---- Syntax: text to a JSON document ----

// "SOURCE:LINE:COL" for a byte offset; columns count bytes, as nlohmann's do.
std::string locate(std::string_view text, const std::string& source, std::size_t offset) {
    const std::string_view before = text.substr(0, std::min(offset, text.size()));
    const std::size_t line = static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n')) + 1;
    const std::size_t lineStart = before.rfind('\n') + 1; // npos + 1 wraps to 0: the first line
    return fmt::format("{}:{}:{}", source, line, before.size() - lineStart + 1);
}

// Offset of the first bracket that opens a level deeper than kMaxSceneNesting.
// Brackets inside strings do not count. Up to the parser's first error this is
// exactly the nesting the parser would build, so nothing deeper gets built.
std::optional<std::size_t> tooDeepAt(std::string_view text) {
    int depth = 0;
    bool inString = false;
    bool escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxSceneNesting) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 1,
// column 10: syntax error ... - invalid literal; last read: '...'; expected ...".
// Keep the reason: the position is ours, and "last read" is dropped because it
// can span several tokens and carry the raw bytes of ill-formed UTF-8.
std::string reasonOf(std::string_view what) {
    if (const auto end = what.find("] "); end != what.npos) what.remove_prefix(end + 2);
    if (what.starts_with("parse error")) {
        if (const auto colon = what.find(": "); colon != what.npos) what.remove_prefix(colon + 2);
    }
    std::string reason(what);
    if (const auto start = reason.find("; last read: '"); start != reason.npos) {
        const auto next = reason.find("'; ", start + 14);
        reason.erase(start, next == reason.npos ? reason.npos : next + 1 - start);
    }
    return reason;
}

// Builds the document through nlohmann's SAX interface rather than json::parse,
// which hides two things: the offset of a number too large for a double (parse
// throws out_of_range without one), and a key written twice (parse keeps the
// last one silently, so a second "radius" would win unseen).
class DocumentBuilder final : public json::json_sax_t {
public:
    json document;
    std::string error;                      // empty while the text is fine
    std::optional<std::size_t> errorOffset; // set for syntax errors

    bool null() override { return add(nullptr); }
    bool boolean(bool value) override { return add(value); }
    bool number_integer(json::number_integer_t value) override { return add(value); }
    bool number_unsigned(json::number_unsigned_t value) override { return add(value); }
    bool number_float(json::number_float_t value, const json::string_t&) override { return add(value); }
    bool string(json::string_t& value) override { return add(value); }
    bool binary(json::binary_t& value) override { return add(json::binary(value)); }
    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(json::string_t& name) override {
        Frame& top = frames_.back();
        if (top.value->contains(name)) {
            const std::string where = openPath();
            error = fmt::format("{}{}duplicate key {}", where, where.empty() ? "" : ": ", json(name).dump());
            return false;
        }
        top.key = name;
        return true;
    }

    bool parse_error(std::size_t position, const std::string& lastToken, const json::exception& e) override {
        // position counts the bytes read, the one the parser stopped at included.
        // A number too large for a double is reported once fully read; its token
        // is exactly the number, so point at where it starts.
        const std::size_t back = e.id == 406 ? lastToken.size() : 1;
        errorOffset = position < back ? 0 : position - back;
        error = reasonOf(e.what());
        return false;
    }

private:
    struct Frame {
        json* value; // an open array or object; earlier siblings are closed, so the pointer stays valid
        std::string key;
    };
    std::vector<Frame> frames_;

    json* place(json value) {
        if (frames_.empty()) {
            document = std::move(value);
            return &document;
        }
        Frame& top = frames_.back();
        if (top.value->is_array()) {
            top.value->push_back(std::move(value));
            return &top.value->back();
        }
        json& slot = (*top.value)[top.key];
        slot = std::move(value);
        return &slot;
    }
    template <typename T> bool add(T&& value) {
        place(json(std::forward<T>(value)));
        return true;
    }
    bool open(json empty) {
        frames_.push_back({place(std::move(empty)), {}});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return true;
    }

    // JSON path of the innermost open container.
    std::string openPath() const {
        std::string path;
        for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
            const Frame& f = frames_[i];
            path = f.value->is_array() ? element(path, f.value->size() - 1) : child(path, f.key);
        }
        return path;
    }
};

// ---- Meaning: JSON document to Scene ----

// Thrown while reading the document and caught once in parseScene: threading a
// Result through every field read would bury the rules under plumbing.
struct Invalid {
    std::string message;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw Invalid{path.empty() ? what : fmt::format("{}: {}", path, what)};
}

// What the person wrote, short enough for a one-line message.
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

template <glm::length_t N> glm::vec<N, float> readVector(const json& v, const std::string& path, NumberRule rule) {
    if (!v.is_array() || v.size() != N)
        fail(path, fmt::format("expected an array of {} numbers, got {}", N, describe(v)));
    glm::vec<N, float> out;
    for (glm::length_t i = 0; i < N; ++i) out[i] = readNumber(v[i], element(path, i), rule);
    return out;
}

// One JSON object whose keys must all be ones the reader knows.
class Fields {
public:
    Fields(const json& object, std::string path, std::initializer_list<std::string_view> known,
           std::string_view owner = "")
        : object_(object), path_(std::move(path)) {
        if (!object.is_object()) fail(path_, "expected an object, got " + describe(object));
        for (const auto& item : object.items()) {
            if (std::find(known.begin(), known.end(), item.key()) == known.end())
                fail(path_, fmt::format("unknown key {}{}", json(item.key()).dump(), owner));
        }
    }

    const json* find(std::string_view key) const {
        const auto it = object_.find(std::string(key));
        return it == object_.end() ? nullptr : &*it;
    }
    std::string path(std::string_view key) const { return child(path_, key); }

    void read(std::string_view key, float& out, NumberRule rule) const {
        if (const json* v = find(key)) out = readNumber(*v, path(key), rule);
    }
    template <glm::length_t N> void read(std::string_view key, glm::vec<N, float>& out, NumberRule rule) const {
        if (const json* v = find(key)) out = readVector<N>(*v, path(key), rule);
    }
    void read(std::string_view key, bool& out) const {
        if (const json* v = find(key)) {
            if (!v->is_boolean()) fail(path(key), "expected true or false, got " + describe(*v));
            out = v->get<bool>();
        }
    }

private:
    const json& object_;
    std::string path_;
};

void requireNonZero(glm::vec3 v, const std::string& path) {
    if (v == glm::vec3(0.0f)) fail(path, "must not be zero, got " + show(v));
}

Camera readCamera(const json& v) {
    const Fields f(v, "camera", {"position", "target", "fov_y_deg"});
    Camera camera;
    f.read("position", camera.position, anyValue);
    f.read("target", camera.target, anyValue);
    f.read("fov_y_deg", camera.fovYDeg, fovRange);
    if (camera.target == camera.position)
        fail(f.path("target"), "must differ from camera.position, got " + show(camera.target));
    return camera;
}

Sky readSky(const json& v) {
    const Fields f(v, "sky", {"top", "bottom"});
    Sky sky;
    f.read("top", sky.top, unitRange);
    f.read("bottom", sky.bottom, unitRange);
    return sky;
}

Light readLight(const json& v) {
    const Fields f(v, "light", {"direction", "color", "ambient"});
    Light light;
    f.read("direction", light.direction, anyValue);
    requireNonZero(light.direction, f.path("direction"));
    f.read("color", light.color, unitRange);
    f.read("ambient", light.ambient, unitRange);
    return light;
}

MirrorDesc readBall(const json& v) {
    const Fields f(v, "ball", {"center", "radius", "reflectance", "normal_map", "tint", "reflections"});
    MirrorDesc ball;
    f.read("center", ball.center, anyValue);
    f.read("radius", ball.radius, positive);
    f.read("reflectance", ball.reflectance, unitRange);
    f.read("tint", ball.tint, nonNegative);
    if (const json* map = f.find("normal_map")) {
        // Empty already means "the shipped flat map"; saying so is leaving the key out.
        if (!map->is_string() || map->get_ref<const std::string&>().empty())
            fail(f.path("normal_map"), "expected a file path, got " + describe(*map));
        ball.normalMap = map->get<std::string>();
    }
    if (const json* mode = f.find("reflections")) {
        if (*mode == "centre")
            ball.reflections = ReflectionMode::Centre;
        else if (*mode == "corrected")
            ball.reflections = ReflectionMode::Corrected;
        else
            fail(f.path("reflections"), "expected \"centre\" or \"corrected\", got " + describe(*mode));
    }
    return ball;
}

Checker readChecker(const json& v, const std::string& path) {
    const Fields f(v, path, {"color", "size"});
    Checker checker;
    f.read("color", checker.color, unitRange);
    f.read("size", checker.size, positive);
    return checker;
}

Orbit readOrbit(const json& v, const std::string& path) {
    const Fields f(v, path, {"center", "axis", "period_s"});
    Orbit orbit;
    f.read("center", orbit.center, anyValue);
    f.read("axis", orbit.axis, anyValue);
    requireNonZero(orbit.axis, f.path("axis"));
    // A negative period is allowed and turns the other way: clockwise seen from
    // the axis tip, since objectCenterAt's angle runs backwards with it.
    f.read("period_s", orbit.periodS, nonZero);
    return orbit;
}

Object readObject(const json& v, const std::string& path) {
    if (!v.is_object()) fail(path, "expected an object, got " + describe(v));
    const auto type = v.find("type");
    if (type == v.end()) fail(path, "missing \"type\" (plane, box or sphere)");
    Object object;
    if (*type == "plane") {
        object.shape = Shape::Plane;
        object.size = {20.0f, 0.0f, 20.0f};
    } else if (*type == "box") {
        object.shape = Shape::Box;
    } else if (*type == "sphere") {
        object.shape = Shape::Sphere;
    } else {
        fail(child(path, "type"), "expected \"plane\", \"box\" or \"sphere\", got " + describe(*type));
    }
    if (object.shape != Shape::Plane && v.contains("checker"))
        fail(child(path, "checker"), "only a plane can have one, not a " + type->get<std::string>());

    const std::string_view extent = object.shape == Shape::Sphere ? "radius" : "size";
    const Fields f(v, path, {"type", "center", extent, "color", "checker", "unlit", "orbit"},
                   " for a " + type->get<std::string>());
    f.read("center", object.center, anyValue);
    f.read("color", object.color, unitRange);
    f.read("unlit", object.unlit);
    if (object.shape == Shape::Sphere) {
        f.read("radius", object.radius, positive);
    } else if (object.shape == Shape::Box) {
        f.read("size", object.size, positive);
    } else if (const json* size = f.find("size")) {
        const glm::vec2 xz = readVector<2>(*size, f.path("size"), positive);
        object.size = {xz.x, 0.0f, xz.y};
    }
    if (const json* checker = f.find("checker")) object.checker = readChecker(*checker, f.path("checker"));
    if (const json* orbit = f.find("orbit")) object.orbit = readOrbit(*orbit, f.path("orbit"));
    return object;
}

Scene readScene(const json& root) {
    if (!root.is_object()) fail("", "the top level must be an object, got " + describe(root));
    const Fields f(root, "", {"camera", "sky", "light", "ball", "objects"});
    Scene scene;
    if (const json* v = f.find("camera")) scene.camera = readCamera(*v);
    if (const json* v = f.find("sky")) scene.sky = readSky(*v);
    if (const json* v = f.find("light")) scene.light = readLight(*v);
    // `ball` is the one mirror's entry.
    if (const json* v = f.find("ball")) scene.mirrors[0] = readBall(*v);
    if (const json* v = f.find("objects")) {
        if (!v->is_array()) fail("objects", "expected an array, got " + describe(*v));
        for (std::size_t i = 0; i < v->size(); ++i) scene.objects.push_back(readObject((*v)[i], element("objects", i)));
    }
    return scene;
}

} // namespace

Result<Scene> parseScene(std::string_view text, const std::string& source) {
    if (text.size() > kMaxSceneBytes)
        return Error{fmt::format("{}: larger than {} MiB, too big for a scene", source, kMaxSceneBytes >> 20)};
    if (const auto deep = tooDeepAt(text))
        return Error{fmt::format("{}: nesting deeper than {}", locate(text, source, *deep), kMaxSceneNesting)};

    DocumentBuilder builder;
    if (!json::sax_parse(text.begin(), text.end(), &builder)) {
        if (builder.errorOffset)
            return Error{fmt::format("{}: {}", locate(text, source, *builder.errorOffset), builder.error)};
        return Error{fmt::format("{}: {}", source, builder.error.empty() ? "not valid JSON" : builder.error)};
    }
    try {
        Scene scene = readScene(builder.document);
        // parent_path() of a bare name is empty, and joining an absolute path
        // replaces the base: both keep the path as written.
        for (MirrorDesc& mirror : scene.mirrors)
            if (!mirror.normalMap.empty())
                mirror.normalMap = (std::filesystem::path(source).parent_path() / mirror.normalMap).string();
        return scene;
    } catch (const Invalid& invalid) {
        return Error{fmt::format("{}: {}", source, invalid.message)};
    }
}

Result<Scene> loadSceneFile(const std::string& path) {
    const auto bytes = readWholeFile(path, kMaxSceneBytes);
    if (!bytes) return bytes.error();
    return parseScene(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path);
}

} // namespace dimple
