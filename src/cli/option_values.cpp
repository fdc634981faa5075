#include "cli/option_values.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace dimple::cli {

namespace {

// Where a number was one part of a value (X,Y,Z; WxH), the whole value.
std::string within(std::string_view part, std::string_view whole) {
    return part == whole ? std::string() : fmt::format(" (in '{}')", whole);
}

} // namespace

template <typename T> Result<T> parseFloat(std::string_view s, const std::string& whole) {
    T value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value))
        return Error{fmt::format("'{}' is not a finite number{}", s, within(s, whole))};
    return value;
}

Result<int> parseInt(std::string_view s, const std::string& whole) {
    int value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range && end == s.data() + s.size())
        return Error{fmt::format("'{}' is out of range{}", s, within(s, whole))};
    if (ec != std::errc() || end != s.data() + s.size())
        return Error{fmt::format("'{}' is not a whole number{}", s, within(s, whole))};
    return value;
}

template Result<float> parseFloat<float>(std::string_view, const std::string&);
template Result<double> parseFloat<double>(std::string_view, const std::string&);

Result<glm::ivec2> parseSize(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return Error{fmt::format("'{}' is not a size WxH", text)};
    const auto w = parseInt(std::string_view(text).substr(0, x), text);
    const auto h = parseInt(std::string_view(text).substr(x + 1), text);
    if (!w) return w.error();
    if (!h) return h.error();
    if (*w <= 0 || *h <= 0 || *w > kMaxDimension || *h > kMaxDimension)
        return Error{fmt::format("size {} is out of range (1..{} on a side)", text, kMaxDimension)};
    return glm::ivec2(*w, *h);
}

Result<glm::vec3> parseVec3(const std::string& text) {
    glm::vec3 v{0.0f};
    std::string_view rest = text;
    for (int i = 0; i < 3; ++i) {
        const auto comma = rest.find(',');
        if ((i < 2) != (comma != std::string_view::npos))
            return Error{fmt::format("'{}' is not three numbers X,Y,Z", text)};
        const auto value = parseFloat<float>(rest.substr(0, comma), text);
        if (!value) return value.error();
        v[i] = *value;
        rest = i < 2 ? rest.substr(comma + 1) : std::string_view{};
    }
    return v;
}

} // namespace dimple::cli
