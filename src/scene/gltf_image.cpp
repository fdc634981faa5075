#include "scene/gltf_image.h"

#include "scene/png_image.h"

#include <fmt/format.h>

#include <cstring>
#include <memory>

// Only the JPEG decoder is compiled, static to this file: the fewer formats
// a file from anywhere can reach, the less code it can attack. The rest of
// stb_image is third-party code, so its warnings are not ours.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#define STBI_NO_FAILURE_STRINGS
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace dimple {
namespace {

Result<GltfImage> fromPng(std::span<const std::uint8_t> bytes, const GltfImageLimits& limits) {
    PngLimits pngLimits;
    pngLimits.maxDimension = limits.maxDimension;
    pngLimits.maxPixels = limits.maxPixels;
    // decodePng names the source before its reason; the caller names the place instead.
    Result<Image16> png = decodePng(bytes, "", pngLimits);
    if (!png) return Error{png.error().message.substr(2)};
    GltfImage image;
    image.width = png->width;
    image.height = png->height;
    image.rgba.resize(std::size_t(image.width) * std::size_t(image.height) * 4);
    const int channels = png->channels;
    const auto to8 = [](std::uint16_t v) { return std::uint8_t((std::uint32_t(v) * 255 + 32767) / 65535); };
    for (std::size_t i = 0; i < image.rgba.size() / 4; ++i) {
        const std::uint16_t* in = &png->pixels[i * std::size_t(channels)];
        const bool grey = channels <= 2;
        std::uint8_t* out = &image.rgba[i * 4];
        out[0] = to8(in[0]);
        out[1] = to8(grey ? in[0] : in[1]);
        out[2] = to8(grey ? in[0] : in[2]);
        out[3] = channels == 2 ? to8(in[1]) : channels == 4 ? to8(in[3]) : 255;
    }
    return image;
}

Result<GltfImage> fromJpeg(std::span<const std::uint8_t> bytes, const GltfImageLimits& limits) {
    const int length = int(std::min<std::size_t>(bytes.size(), 0x7fffffff));
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels))
        return Error{"not a JPEG stb_image can read"};
    const std::string size = fmt::format("image is {}x{} pixels", width, height);
    if (width > limits.maxDimension || height > limits.maxDimension)
        return Error{fmt::format("{}; the largest allowed is {} on a side", size, limits.maxDimension)};
    if (std::uint64_t(width) * std::uint64_t(height) > limits.maxPixels)
        return Error{fmt::format("{}; the largest allowed is {} pixels", size, limits.maxPixels)};
    const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4), stbi_image_free);
    if (!pixels) return Error{"truncated or corrupt JPEG"};
    GltfImage image;
    image.width = width;
    image.height = height;
    image.rgba.assign(pixels.get(), pixels.get() + std::size_t(width) * std::size_t(height) * 4);
    return image;
}

} // namespace

Result<GltfImage> decodeGltfImage(std::span<const std::uint8_t> bytes, const GltfImageLimits& limits) {
    static constexpr std::uint8_t kPng[] = {0x89, 'P', 'N', 'G'};
    static constexpr std::uint8_t kJpeg[] = {0xFF, 0xD8, 0xFF};
    if (bytes.size() >= 4 && std::memcmp(bytes.data(), kPng, 4) == 0) return fromPng(bytes, limits);
    if (bytes.size() >= 3 && std::memcmp(bytes.data(), kJpeg, 3) == 0) return fromJpeg(bytes, limits);
    return Error{"neither PNG nor JPEG, the two image formats glTF has"};
}

} // namespace dimple
