#include "app/screenshot.h"

#include "core/atomic_file.h"
#include "scene/jpeg_image.h"
#include "scene/png_image.h"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>
#include <filesystem>

namespace dimple::app {

std::string screenshotFileName(std::string_view extension) {
    const std::time_t now = std::time(nullptr);
    const std::string stem = fmt::format("dimple-{:%Y%m%d-%H%M%S}", fmt::localtime(now));
    std::string name = stem + std::string(extension);
    for (int i = 2; std::filesystem::exists(name); ++i) name = fmt::format("{}-{}{}", stem, i, extension);
    return name;
}

Status saveScreenshot(const std::string& path, const render::RenderTarget& target, const PictureEncoding& encoding) {
    const auto bytes = encodeScreenshot(path, target, encoding);
    if (!bytes) return bytes.error();
    return writeFileAtomic(path, *bytes);
}

Result<std::vector<std::uint8_t>> encodeScreenshot(const std::string& name, const render::RenderTarget& target,
                                                   const PictureEncoding& encoding) {
    return encodePicture(name, render::readPixels(target), target.width, target.height, encoding);
}

Result<std::vector<std::uint8_t>> encodePicture(const std::string& name, std::span<const std::uint8_t> rgba, int width,
                                                int height, const PictureEncoding& encoding) {
    Image16 image;
    image.width = width;
    image.height = height;
    image.channels = 3;
    image.sourceBitDepth = 8;
    image.pixels.resize(std::size_t(width) * std::size_t(height) * 3);
    for (std::size_t i = 0, n = std::size_t(width) * std::size_t(height); i < n; ++i)
        for (std::size_t c = 0; c < 3; ++c) image.pixels[3 * i + c] = std::uint16_t(rgba[4 * i + c] * 257);
    if (encoding.format == PictureFormat::Jpeg) return encodeJpeg(name, image, encoding.jpegQuality);
    return encodePngFile(name, image, 8);
}

} // namespace dimple::app
