#include "support/gltf_builder.h"

#include <fstream>
#include <stdexcept>
#include <string_view>

namespace dimple::test {

GltfBuilder::GltfBuilder() {
    json = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", nlohmann::json::array()}}}}};
}

int GltfBuilder::addView(const void* data, std::size_t bytes, std::size_t byteStride) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (byteStride != 0) view["byteStride"] = byteStride;
    const auto* p = static_cast<const std::uint8_t*>(data);
    bin.insert(bin.end(), p, p + bytes);
    json["bufferViews"].push_back(view);
    return int(json["bufferViews"].size()) - 1;
}

int GltfBuilder::addAccessorOn(int view, std::size_t byteOffset, std::size_t count, const char* type, int componentType,
                               bool normalized) {
    nlohmann::json accessor = {{"componentType", componentType}, {"count", count}, {"type", type}};
    if (view >= 0) accessor["bufferView"] = view;
    if (byteOffset != 0) accessor["byteOffset"] = byteOffset;
    if (normalized) accessor["normalized"] = true;
    json["accessors"].push_back(accessor);
    return int(json["accessors"].size()) - 1;
}

int GltfBuilder::addMesh(const nlohmann::json& attributes, int indices, int mode) {
    nlohmann::json primitive = {{"attributes", attributes}, {"mode", mode}};
    if (indices >= 0) primitive["indices"] = indices;
    json["meshes"].push_back({{"primitives", {primitive}}});
    return int(json["meshes"].size()) - 1;
}

int GltfBuilder::addNode(const nlohmann::json& node) {
    json["nodes"].push_back(node);
    return int(json["nodes"].size()) - 1;
}

int GltfBuilder::addRootNode(const nlohmann::json& node) {
    const int index = addNode(node);
    json["scenes"][0]["nodes"].push_back(index);
    return index;
}

std::string GltfBuilder::gltfText(const std::string& binUri) const {
    nlohmann::json out = json;
    if (!bin.empty())
        out["buffers"] = {{{"byteLength", bin.size()},
                           {"uri", binUri.empty() ? "data:application/octet-stream;base64," + base64(bin) : binUri}}};
    return out.dump();
}

std::vector<std::uint8_t> GltfBuilder::glb() const {
    nlohmann::json out = json;
    if (!bin.empty()) out["buffers"] = {{{"byteLength", bin.size()}}};
    return packGlb(out.dump(), bin);
}

void GltfBuilder::write(const std::string& path, bool binary, const std::string& binName) const {
    if (binary) return writeBytes(path, glb());
    const std::string text = gltfText(binName);
    writeBytes(path, {text.begin(), text.end()});
    if (!binName.empty()) writeBytes(path.substr(0, path.find_last_of('/') + 1) + binName, bin);
}

std::size_t GltfBuilder::componentsOf(const char* type) {
    const std::string_view t(type);
    if (t == "SCALAR") return 1;
    if (t == "VEC2") return 2;
    if (t == "VEC3") return 3;
    if (t == "VEC4") return 4;
    throw std::invalid_argument("GltfBuilder: no such accessor type");
}

std::vector<std::uint8_t> packGlb(const std::string& json, const std::vector<std::uint8_t>& bin) {
    std::vector<std::uint8_t> out;
    const auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
    };
    const std::size_t jsonPadded = (json.size() + 3) / 4 * 4, binPadded = (bin.size() + 3) / 4 * 4;
    const std::size_t total = 12 + 8 + jsonPadded + (bin.empty() ? 0 : 8 + binPadded);
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(std::uint32_t(total));
    u32(std::uint32_t(jsonPadded));
    u32(0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    out.resize(20 + jsonPadded, ' ');
    if (!bin.empty()) {
        u32(std::uint32_t(binPadded));
        u32(0x004E4942);
        out.insert(out.end(), bin.begin(), bin.end());
        out.resize(total, 0);
    }
    return out;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = std::uint32_t(bytes[i]) << 16 |
                                (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                                (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        out += kDigits[n >> 18 & 63];
        out += kDigits[n >> 12 & 63];
        out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
        out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
    }
    return out;
}

void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
}

} // namespace dimple::test
