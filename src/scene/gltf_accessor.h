#pragma once
// Decoding one glTF accessor: the typed, strided, possibly sparse view of a
// buffer that every vertex attribute and index list is read through. The
// parser's types stay in gltf_file.cpp, which resolves an accessor's buffer
// views into the spans here; everything this reads is bounds-checked first.

#include "core/result.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dimple {

// glTF's componentType values (they are OpenGL's).
enum class GltfComponent : int {
    Byte = 5120,
    UnsignedByte = 5121,
    Short = 5122,
    UnsignedShort = 5123,
    UnsignedInt = 5125,
    Float = 5126,
};

struct GltfSparse {
    std::size_t count = 0;
    std::span<const std::uint8_t> indicesView; // the whole bufferView
    std::size_t indicesOffset = 0;
    int indexComponent = 0;
    std::span<const std::uint8_t> valuesView;
    std::size_t valuesOffset = 0;
};

struct GltfAccessorData {
    std::span<const std::uint8_t> view; // the whole bufferView; empty with hasView false: all zeros
    bool hasView = false;
    std::size_t byteOffset = 0; // into view
    std::size_t byteStride = 0; // 0: elements tightly packed
    int component = 0;          // a GltfComponent value, unchecked
    int components = 1;         // per element: 1 (SCALAR) to 4 (VEC4)
    bool normalized = false;
    std::size_t count = 0;
    std::optional<GltfSparse> sparse;
};

// Errors read "WHERE: what is wrong" (WHERE is `where`, or its `.sparse.indices`
// and the like). Floats: components per element, row after row; normalized
// integers become [0, 1] (unsigned) or [-1, 1] (signed) by the spec's formulas,
// other integers their value.
Result<std::vector<float>> readAccessorFloats(const GltfAccessorData& accessor, const std::string& where);
// Index lists: scalar UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT.
Result<std::vector<std::uint32_t>> readAccessorIndices(const GltfAccessorData& accessor, const std::string& where);

} // namespace dimple
