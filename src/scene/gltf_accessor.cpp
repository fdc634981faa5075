#include "scene/gltf_accessor.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstring>

namespace dimple {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian, read in place");

std::size_t componentBytes(int component) {
    switch (GltfComponent(component)) {
    case GltfComponent::Byte:
    case GltfComponent::UnsignedByte: return 1;
    case GltfComponent::Short:
    case GltfComponent::UnsignedShort: return 2;
    case GltfComponent::UnsignedInt:
    case GltfComponent::Float: return 4;
    }
    return 0;
}

template <typename T> T load(const std::uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
}

float loadFloat(const std::uint8_t* p, int component, bool normalized) {
    switch (GltfComponent(component)) {
    case GltfComponent::Byte: return normalized ? std::max(load<std::int8_t>(p) / 127.0f, -1.0f) : load<std::int8_t>(p);
    case GltfComponent::UnsignedByte: return normalized ? load<std::uint8_t>(p) / 255.0f : load<std::uint8_t>(p);
    case GltfComponent::Short:
        return normalized ? std::max(load<std::int16_t>(p) / 32767.0f, -1.0f) : load<std::int16_t>(p);
    case GltfComponent::UnsignedShort: return normalized ? load<std::uint16_t>(p) / 65535.0f : load<std::uint16_t>(p);
    case GltfComponent::UnsignedInt:
        return normalized ? float(load<std::uint32_t>(p) / 4294967295.0) : float(load<std::uint32_t>(p));
    case GltfComponent::Float: return load<float>(p);
    }
    return 0.0f;
}

std::uint32_t loadUnsigned(const std::uint8_t* p, int component) {
    switch (GltfComponent(component)) {
    case GltfComponent::UnsignedByte: return load<std::uint8_t>(p);
    case GltfComponent::UnsignedShort: return load<std::uint16_t>(p);
    default: return load<std::uint32_t>(p);
    }
}

bool isUnsignedIndex(int component) {
    return component == int(GltfComponent::UnsignedByte) || component == int(GltfComponent::UnsignedShort) ||
           component == int(GltfComponent::UnsignedInt);
}

// Whether `count` elements of `elementBytes`, `stride` apart from `offset`,
// lie inside `size` bytes; written so that no product can overflow.
bool fits(std::size_t offset, std::size_t stride, std::size_t count, std::size_t elementBytes, std::size_t size) {
    if (count == 0) return offset <= size;
    if (offset > size || elementBytes > size - offset) return false;
    const std::size_t room = size - offset - elementBytes;
    return count == 1 || stride <= room / (count - 1);
}

std::string pastEnd(std::size_t count, std::size_t elementBytes, std::size_t offset, std::size_t size) {
    return fmt::format("{} elements of {} bytes from byte {} reach past the end of the bufferView ({} bytes)", count,
                       elementBytes, offset, size);
}

// Checks every range first, so nothing is allocated (by `allocate`) for
// what a file merely declares; then each element's bytes go to `store`,
// the dense ones and then the sparse substitutions.
template <typename Allocate, typename Store>
Status decode(const GltfAccessorData& a, const std::string& where, Allocate allocate, Store store) {
    const std::size_t bytes = componentBytes(a.component);
    if (bytes == 0) return Error{fmt::format("{}: componentType {} is not one glTF has", where, a.component)};
    if (a.components < 1 || a.components > 4) return Error{where + ": type must be SCALAR, VEC2, VEC3 or VEC4 here"};
    const std::size_t elementBytes = bytes * std::size_t(a.components);
    const std::size_t stride = a.byteStride != 0 ? a.byteStride : elementBytes;
    if (a.hasView && stride < elementBytes)
        return Error{fmt::format("{}: its bufferView's byteStride {} is less than the element's {} bytes", where,
                                 a.byteStride, elementBytes)};
    if (a.hasView && !fits(a.byteOffset, stride, a.count, elementBytes, a.view.size()))
        return Error{where + ": " + pastEnd(a.count, elementBytes, a.byteOffset, a.view.size())};
    const GltfSparse s = a.sparse.value_or(GltfSparse{});
    const std::size_t indexBytes = componentBytes(s.indexComponent);
    if (a.sparse) {
        if (s.count > a.count)
            return Error{
                fmt::format("{}.sparse.count: {} is more than the accessor's {} elements", where, s.count, a.count)};
        if (!isUnsignedIndex(s.indexComponent))
            return Error{where +
                         ".sparse.indices.componentType: must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"};
        if (!fits(s.indicesOffset, indexBytes, s.count, indexBytes, s.indicesView.size()))
            return Error{where +
                         ".sparse.indices: " + pastEnd(s.count, indexBytes, s.indicesOffset, s.indicesView.size())};
        if (!fits(s.valuesOffset, elementBytes, s.count, elementBytes, s.valuesView.size()))
            return Error{where +
                         ".sparse.values: " + pastEnd(s.count, elementBytes, s.valuesOffset, s.valuesView.size())};
    }
    allocate();
    if (a.hasView)
        for (std::size_t e = 0; e < a.count; ++e) store(a.view.data() + a.byteOffset + e * stride, e);
    const auto sparseIndex = [&](std::size_t i) {
        return loadUnsigned(s.indicesView.data() + s.indicesOffset + i * indexBytes, s.indexComponent);
    };
    for (std::size_t i = 0; i < s.count; ++i) {
        const std::uint32_t e = sparseIndex(i);
        if (e >= a.count || (i > 0 && e <= sparseIndex(i - 1)))
            return Error{fmt::format("{}.sparse.indices: element {} is {}; they must increase and stay below {}", where,
                                     i, e, a.count)};
        store(s.valuesView.data() + s.valuesOffset + i * elementBytes, e);
    }
    return Ok{};
}

} // namespace

Result<std::vector<float>> readAccessorFloats(const GltfAccessorData& a, const std::string& where) {
    const std::size_t n = std::size_t(std::clamp(a.components, 1, 4));
    const std::size_t bytes = std::max<std::size_t>(componentBytes(a.component), 1);
    std::vector<float> out;
    const auto allocate = [&] { out.assign(a.count * n, 0.0f); };
    const Status status = decode(a, where, allocate, [&](const std::uint8_t* p, std::size_t e) {
        for (std::size_t c = 0; c < n; ++c) out[e * n + c] = loadFloat(p + c * bytes, a.component, a.normalized);
    });
    if (!status) return status.error();
    return out;
}

Result<std::vector<std::uint32_t>> readAccessorIndices(const GltfAccessorData& a, const std::string& where) {
    if (!isUnsignedIndex(a.component) || a.components != 1)
        return Error{where + ": indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"};
    std::vector<std::uint32_t> out;
    const auto allocate = [&] { out.assign(a.count, 0); };
    const Status status = decode(a, where, allocate,
                                 [&](const std::uint8_t* p, std::size_t e) { out[e] = loadUnsigned(p, a.component); });
    if (!status) return status.error();
    return out;
}

} // namespace dimple
