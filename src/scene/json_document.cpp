#include "scene/json_document.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <vector>

namespace dimple {

using json = nlohmann::json;

std::string jsonChild(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string jsonElement(const std::string& path, std::size_t index) { return fmt::format("{}[{}]", path, index); }

namespace {

// "SOURCE:LINE:COL" for a byte offset; columns count bytes, as nlohmann's do.
std::string locate(std::string_view text, const std::string& source, std::size_t offset) {
    const std::string_view before = text.substr(0, std::min(offset, text.size()));
    const std::size_t line = static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n')) + 1;
    const std::size_t lineStart = before.rfind('\n') + 1; // npos + 1 wraps to 0: the first line
    return fmt::format("{}:{}:{}", source, line, before.size() - lineStart + 1);
}

// Just past the string whose quote is text[open]; text.size() when it never closes.
std::size_t pastString(std::string_view text, std::size_t open) {
    for (std::size_t i = open + 1; i < text.size(); ++i) {
        if (text[i] == '\\')
            ++i;
        else if (text[i] == '"')
            return i + 1;
    }
    return text.size();
}

// Offset of the first bracket that opens a level deeper than maxNesting.
// Brackets inside strings do not count. Up to the parser's first error this is
// exactly the nesting the parser would build, so nothing deeper gets built.
std::optional<std::size_t> tooDeepAt(std::string_view text, int maxNesting) {
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {
            i = pastString(text, i) - 1;
        } else if (c == '[' || c == '{') {
            if (++depth > maxNesting) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

// Where the n-th key (from 1) opens: a string followed, past whitespace, by a
// colon. nlohmann's SAX interface tells a key no position, so it is found
// again here, in text the parser has read that far without error, where every
// string is a token.
std::size_t keyOffset(std::string_view text, std::size_t n) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '"') continue;
        const std::size_t end = pastString(text, i);
        const std::size_t next = text.find_first_not_of(" \t\r\n", end);
        if (next != text.npos && text[next] == ':' && --n == 0) return i;
        i = end - 1;
    }
    return text.size();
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
    explicit DocumentBuilder(std::string_view text) : text_(text) {}

    json document;
    std::string error;                      // empty while the text is fine
    std::optional<std::size_t> errorOffset; // where the error is, when it has a place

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
        ++keys_;
        Frame& top = frames_.back();
        if (top.value->contains(name)) {
            const std::string where = openPath();
            error = fmt::format("{}{}duplicate key {}", where, where.empty() ? "" : ": ", json(name).dump());
            errorOffset = keyOffset(text_, keys_);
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
    std::string_view text_;
    std::vector<Frame> frames_;
    std::size_t keys_ = 0; // keys read so far, in the order of the text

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
            path = f.value->is_array() ? jsonElement(path, f.value->size() - 1) : jsonChild(path, f.key);
        }
        return path;
    }
};

} // namespace

Result<json> readJsonDocument(std::string_view text, const std::string& source, int maxNesting) {
    if (const auto deep = tooDeepAt(text, maxNesting))
        return Error{fmt::format("{}: nesting deeper than {}", locate(text, source, *deep), maxNesting)};
    DocumentBuilder builder(text);
    if (!json::sax_parse(text.begin(), text.end(), &builder)) {
        if (builder.errorOffset)
            return Error{fmt::format("{}: {}", locate(text, source, *builder.errorOffset), builder.error)};
        return Error{fmt::format("{}: {}", source, builder.error.empty() ? "not valid JSON" : builder.error)};
    }
    return std::move(builder.document);
}

} // namespace dimple
