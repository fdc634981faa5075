#include "scene/gltf_preflight.h"

#include "core/read_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <optional>

namespace dimple {
namespace {

using json = nlohmann::json;

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

constexpr std::uint32_t kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;
// A glTF nests five or six deep; tinygltf's parse builds whatever depth it is given.
constexpr int kMaxNesting = 64;

Error glb(const std::string& what) { return Error{"GLB: " + what}; }

} // namespace

Result<GltfContainer> splitGlb(std::span<const std::uint8_t> bytes) {
    if (bytes.size() < 12) return glb("the file ends inside the 12-byte header");
    if (std::memcmp(bytes.data(), "glTF", 4) != 0) return glb("bad magic: a binary glTF file starts with \"glTF\"");
    if (const std::uint32_t version = le32(&bytes[4]); version != 2)
        return glb(fmt::format("version {}; dimple reads version 2", version));
    const std::uint32_t length = le32(&bytes[8]);
    if (length != bytes.size())
        return glb(fmt::format("the header gives a length of {} bytes, but the file has {}", length, bytes.size()));
    GltfContainer container;
    container.glb = bytes;
    for (std::size_t at = 12, chunk = 0; at < length; ++chunk) {
        if (length - at < 8) return glb(fmt::format("the chunk at byte {} ends inside its 8-byte header", at));
        const std::uint32_t chunkLength = le32(&bytes[at]), type = le32(&bytes[at + 4]);
        if (chunkLength > length - at - 8)
            return glb(fmt::format("the chunk at byte {} says it has {} bytes, but only {} follow it", at, chunkLength,
                                   length - at - 8));
        const auto data = bytes.subspan(at + 8, chunkLength);
        if (chunk == 0 && (type != kJsonChunk || chunkLength == 0)) return glb("the first chunk must be JSON");
        if (chunk == 0) container.json = {reinterpret_cast<const char*>(data.data()), data.size()};
        // Like tinygltf, which reads the BIN chunk only second and word-aligned.
        if (chunk == 1 && type == kBinChunk && chunkLength % 4 != 0)
            return glb(fmt::format("the BIN chunk has {} bytes, not a multiple of 4", chunkLength));
        if (chunk == 1 && type == kBinChunk) container.bin = data;
        at += 8 + std::size_t(chunkLength);
    }
    if (container.json.empty()) return glb("the file has no JSON chunk");
    return container;
}

namespace {

struct Invalid {
    std::string message;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw Invalid{where + ": " + what}; }

json parseJson(std::string_view text) {
    bool tooDeep = false;
    const json::parser_callback_t limitDepth = [&](int depth, json::parse_event_t event, json&) {
        const bool opens = event == json::parse_event_t::object_start || event == json::parse_event_t::array_start;
        if (opens && depth > kMaxNesting) tooDeep = true;
        return !tooDeep;
    };
    json document;
    try {
        document = json::parse(text.begin(), text.end(), limitDepth);
    } catch (const json::parse_error& e) {
        // "[json.exception.parse_error.101] parse error at line 1, column 9: syntax error ..."
        std::string what = e.what();
        if (const auto at = what.find("parse error at "); at != what.npos) what.erase(0, at + 15);
        const auto colon = what.find(": ");
        if (colon == what.npos) fail("JSON", what);
        fail(what.substr(0, colon), what.substr(colon + 2));
    }
    if (tooDeep) fail("JSON", fmt::format("nests deeper than {} levels", kMaxNesting));
    if (!document.is_object()) fail("JSON", "the top level must be an object");
    return document;
}

std::string decodePercents(const std::string& uri, const std::string& where) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%') {
            if (i + 2 >= uri.size() || !std::isxdigit(static_cast<unsigned char>(uri[i + 1])) ||
                !std::isxdigit(static_cast<unsigned char>(uri[i + 2])))
                fail(where, "a '%' that is not followed by two hex digits");
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// The checked path of a URI inside `folder`; see preflightGltf.
std::string pathInFolder(const std::string& name, const std::string& folder, const std::string& where) {
    namespace fs = std::filesystem;
    const fs::path relative(name);
    const auto colon = name.find(':'), slash = name.find('/');
    if (colon != name.npos && (slash == name.npos || colon < slash))
        fail(where, "'" + name + "' is not a relative path; only those and data: URIs are read");
    if (name.empty() || relative.is_absolute()) fail(where, "'" + name + "' is absolute; only relative paths are read");
    if (std::any_of(relative.begin(), relative.end(), [](const fs::path& part) { return part == ".."; }))
        fail(where, "'" + name + "' leads out of the asset's folder");
    if (folder.empty()) fail(where, "'" + name + "' names a file, and this asset has no folder to read files from");
    const std::string path = (fs::path(folder) / relative).string();
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) fail(where, path + " is a device, not a file");
        if (S_ISFIFO(st.st_mode)) fail(where, path + " is a FIFO, not a file");
        if (S_ISDIR(st.st_mode)) fail(where, path + " is a directory, not a file");
        std::error_code e1, e2;
        const fs::path real = fs::canonical(path, e1), base = fs::canonical(folder, e2);
        const auto [mismatch, end] = std::mismatch(base.begin(), base.end(), real.begin(), real.end());
        if (!e1 && !e2 && mismatch != base.end())
            fail(where, path + " leads out of the asset's folder through a symbolic link");
    }
    return path;
}

const json* member(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

std::optional<std::uint64_t> unsignedMember(const json& object, const char* key) {
    const json* value = member(object, key);
    if (!value || !value->is_number_unsigned()) return std::nullopt;
    return value->get<std::uint64_t>();
}

std::optional<std::string> fileUri(const json& object) {
    const json* uri = member(object, "uri");
    if (!uri || !uri->is_string()) return std::nullopt;
    const std::string& text = uri->get_ref<const std::string&>();
    if (text.starts_with("data:")) return std::nullopt;
    return text;
}

struct Reader {
    const std::string& folder;
    std::uint64_t budget;
    GltfFiles files;

    const std::vector<std::uint8_t>& read(const std::string& uri, const std::string& where) {
        const std::string name = decodePercents(uri, where);
        if (const auto it = files.find(name); it != files.end()) return it->second;
        Result<std::vector<std::uint8_t>> bytes = readWholeFile(pathInFolder(name, folder, where), budget);
        if (!bytes) fail(where, bytes.error().message);
        budget -= bytes->size();
        return files[name] = std::move(*bytes);
    }
};

void checkExtensions(const json& document) {
    const json* required = member(document, "extensionsRequired");
    if (!required || !required->is_array()) return;
    for (std::size_t i = 0; i < required->size(); ++i) {
        const json& name = (*required)[i];
        if (!name.is_string()) continue;
        const auto& text = name.get_ref<const std::string&>();
        if (std::find(std::begin(kGltfSupportedExtensions), std::end(kGltfSupportedExtensions), text) ==
            std::end(kGltfSupportedExtensions))
            fail(fmt::format("extensionsRequired[{}]", i),
                 fmt::format("{} is not supported; dimple reads {}", text, fmt::join(kGltfSupportedExtensions, ", ")));
    }
}

// Each buffer's byteLength as the file declares it (tinygltf makes the data
// exactly that long, or fails).
std::vector<std::uint64_t> checkBuffers(const json& document, const GltfContainer& container, Reader& reader) {
    std::vector<std::uint64_t> lengths;
    const json* buffers = member(document, "buffers");
    if (!buffers || !buffers->is_array()) return lengths;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        const json& buffer = (*buffers)[i];
        const std::string where = fmt::format("buffers[{}]", i);
        if (!buffer.is_object()) fail(where, "must be an object");
        const auto length = unsignedMember(buffer, "byteLength");
        if (!length) fail(where + ".byteLength", "must be a whole number of bytes");
        lengths.push_back(*length);
        if (const auto uri = fileUri(buffer)) {
            const auto& bytes = reader.read(*uri, where + ".uri");
            if (bytes.size() != *length)
                fail(where + ".uri", fmt::format("'{}' has {} bytes; byteLength says {}", *uri, bytes.size(), *length));
        } else if (!member(buffer, "uri")) {
            if (container.glb.empty()) fail(where, "has no uri, and only a .glb's first buffer may go without");
            if (*length > container.bin.size())
                fail(where + ".byteLength",
                     fmt::format("{} bytes, more than the {} of the GLB's BIN chunk", *length, container.bin.size()));
        }
    }
    return lengths;
}

void checkBufferViews(const json& document, const std::vector<std::uint64_t>& bufferLengths) {
    const json* views = member(document, "bufferViews");
    if (!views || !views->is_array()) return;
    for (std::size_t i = 0; i < views->size(); ++i) {
        const json& view = (*views)[i];
        const std::string where = fmt::format("bufferViews[{}]", i);
        if (!view.is_object()) fail(where, "must be an object");
        const json* buffer = member(view, "buffer");
        if (!buffer || !buffer->is_number_integer() || buffer->get<std::int64_t>() < 0 ||
            buffer->get<std::uint64_t>() >= bufferLengths.size())
            fail(where + ".buffer", fmt::format("must name one of the {} buffers", bufferLengths.size()));
        const auto length = unsignedMember(view, "byteLength");
        if (!length || *length == 0) fail(where + ".byteLength", "must be a whole number of bytes, at least 1");
        // tinygltf reads a byteOffset that is not a whole number as 0, and so does this.
        const std::uint64_t offset = unsignedMember(view, "byteOffset").value_or(0);
        const std::uint64_t size = bufferLengths[buffer->get<std::size_t>()];
        if (offset > size || *length > size - offset)
            fail(where, fmt::format("bytes {} to {} reach past the end of buffers[{}] ({} bytes)", offset,
                                    offset + *length, buffer->get<std::size_t>(), size));
    }
}

void readImages(const json& document, Reader& reader) {
    const json* images = member(document, "images");
    if (!images || !images->is_array()) return;
    for (std::size_t i = 0; i < images->size(); ++i)
        if ((*images)[i].is_object())
            if (const auto uri = fileUri((*images)[i])) reader.read(*uri, fmt::format("images[{}].uri", i));
}

} // namespace

Result<GltfFiles> preflightGltf(const GltfContainer& container, const std::string& folder, std::uint64_t maxBytes) {
    try {
        const json document = parseJson(container.json);
        checkExtensions(document);
        Reader reader{folder, maxBytes, {}};
        checkBufferViews(document, checkBuffers(document, container, reader));
        readImages(document, reader);
        return std::move(reader.files);
    } catch (const Invalid& invalid) {
        return Error{invalid.message};
    } catch (const json::exception& e) {
        return Error{std::string("JSON: ") + e.what()};
    }
}

} // namespace dimple
