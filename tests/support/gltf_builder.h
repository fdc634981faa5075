#pragma once
// glTF files made by the tests themselves: JSON built with nlohmann, one
// binary buffer appended to view by view, written as .gltf (the buffer
// embedded as a data: URI, or beside it as a .bin) or packed as .glb.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace dimple::test {

inline constexpr int kGlByte = 5120, kGlUnsignedByte = 5121, kGlShort = 5122, kGlUnsignedShort = 5123,
                     kGlUnsignedInt = 5125, kGlFloat = 5126;

class GltfBuilder {
public:
    GltfBuilder();

    nlohmann::json json;
    std::vector<std::uint8_t> bin;

    // Appends the bytes, 4-aligned, as a new bufferView; returns its index.
    int addView(const void* data, std::size_t bytes, std::size_t byteStride = 0);
    template <typename T> int addView(const std::vector<T>& values, std::size_t byteStride = 0) {
        return addView(values.data(), values.size() * sizeof(T), byteStride);
    }
    // An accessor over a new view of `values`, elements of `type` ("VEC3").
    template <typename T>
    int addAccessor(const std::vector<T>& values, const char* type, int componentType, bool normalized = false) {
        const std::size_t components = componentsOf(type);
        return addAccessorOn(addView(values), 0, values.size() / components, type, componentType, normalized);
    }
    int addAccessorOn(int view, std::size_t byteOffset, std::size_t count, const char* type, int componentType,
                      bool normalized = false);
    int addPositions(const std::vector<float>& xyz) { return addAccessor(xyz, "VEC3", kGlFloat); }
    // A mesh of one primitive with these attributes (name -> accessor), indices (-1: none) and mode.
    int addMesh(const nlohmann::json& attributes, int indices = -1, int mode = 4);
    // A node; returns its index. Add it to scenes[0].nodes yourself, or use addRootNode.
    int addNode(const nlohmann::json& node);
    int addRootNode(const nlohmann::json& node);

    // The whole buffer as buffers[0]: embedded as a data: URI, or named `binUri`.
    std::string gltfText(const std::string& binUri = "") const;
    std::vector<std::uint8_t> glb() const;
    // Writes path (.gltf or .glb by the flag); with a binName, the buffer goes beside it in that file.
    void write(const std::string& path, bool binary, const std::string& binName = "") const;

    static std::size_t componentsOf(const char* type);
};

// A GLB from a JSON chunk and an optional BIN chunk, each padded to 4 bytes.
std::vector<std::uint8_t> packGlb(const std::string& json, const std::vector<std::uint8_t>& bin);
std::string base64(const std::vector<std::uint8_t>& bytes);
void writeBytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

} // namespace dimple::test
