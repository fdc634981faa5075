#include "support/image_compare.h"

#include "core/color.h"
#include "scene/gltf_asset.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace dimple::test {

namespace {

glm::u8vec3 toBytes(glm::vec3 srgb) { return glm::u8vec3(glm::round(255.0f * glm::clamp(srgb, 0.0f, 1.0f))); }

// One pass of a square erosion along rows or columns: a pixel survives if all pixels within `pixels` of it on that line
// are set.
std::vector<std::uint8_t> erodeLine(const std::vector<std::uint8_t>& in, int width, int height, int pixels,
                                    bool alongRows) {
    std::vector<std::uint8_t> out(in.size(), 0);
    const int length = alongRows ? width : height, lines = alongRows ? height : width;
    for (int line = 0; line < lines; ++line) {
        auto index = [&](int k) {
            return alongRows ? static_cast<std::size_t>(line) * width + k : static_cast<std::size_t>(k) * width + line;
        };
        // Distance to the nearest unset pixel before k, so each line costs O(length).
        int lastUnset = -1 - pixels; // beyond the border counts as set
        std::vector<int> sinceUnset(length);
        for (int k = 0; k < length; ++k) {
            if (!in[index(k)]) lastUnset = k;
            sinceUnset[k] = k - lastUnset;
        }
        int nextUnset = length + pixels;
        for (int k = length - 1; k >= 0; --k) {
            if (!in[index(k)]) nextUnset = k;
            out[index(k)] = sinceUnset[k] > pixels && nextUnset - k > pixels;
        }
    }
    return out;
}

bool writePng(const std::string& path, const RgbImage& image) {
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), image.width * 3, nullptr)) {
        std::fprintf(stderr, "writeDebugImage: %s: %s\n", path.c_str(), png.message);
        return false;
    }
    return true;
}

bool writePpm(const std::string& path, const RgbImage& image) {
    std::ofstream out(path, std::ios::binary);
    out << "P6\n" << image.width << ' ' << image.height << "\n255\n";
    out.write(reinterpret_cast<const char*>(image.rgb.data()), static_cast<std::streamsize>(image.rgb.size()));
    if (!out) {
        std::fprintf(stderr, "writeDebugImage: %s: cannot write\n", path.c_str());
        return false;
    }
    return true;
}

} // namespace

glm::u8vec3 RgbImage::at(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

std::vector<glm::u8vec3> scenePalette(const Scene& scene) {
    std::vector<glm::u8vec3> palette;
    auto add = [&palette](glm::vec3 c) {
        const glm::u8vec3 b = toBytes(c);
        if (std::find(palette.begin(), palette.end(), b) == palette.end()) palette.push_back(b);
    };
    for (const Object& o : scene.objects) {
        if (o.shape == Shape::Model) continue; // its colours are its file's
        add(o.color);
        if (o.checker) add(o.checker->color);
    }
    for (const SceneModel& model : scene.models)
        if (model.asset)
            for (const GltfMaterial& m : model.asset->materials)
                if (m.unlit) add(linearToSrgb(glm::vec3(m.baseColorFactor)));
    add(scene.sky.top);
    add(scene.sky.bottom);
    return palette;
}

int nearestPaletteIndex(glm::u8vec3 c, const std::vector<glm::u8vec3>& palette) {
    int best = -1, bestDistance = 0;
    for (int i = 0; i < static_cast<int>(palette.size()); ++i) {
        const glm::ivec3 d = glm::ivec3(c) - glm::ivec3(palette[i]);
        const int distance = d.x * d.x + d.y * d.y + d.z * d.z;
        if (best < 0 || distance < bestDistance) best = i, bestDistance = distance;
    }
    return best;
}

double MatchStats::share() const { return pixels > 0 ? static_cast<double>(matching) / pixels : 0.0; }

namespace {

// The pixels of the eroded mask where `same` holds for a's and b's colours.
template <typename Same>
MatchStats countMatching(const char* name, const RgbImage& a, const RgbImage& b, const std::vector<std::uint8_t>& mask,
                         int erodePixels, Same same) {
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    if (a.width != b.width || a.height != b.height || mask.size() != pixels || a.rgb.size() != 3 * pixels ||
        b.rgb.size() != 3 * pixels)
        throw std::invalid_argument(std::string(name) + ": images and mask differ in size");
    const std::vector<std::uint8_t> kept = erode(mask, a.width, a.height, erodePixels);
    MatchStats stats;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            if (!kept[static_cast<std::size_t>(y) * a.width + x]) continue;
            ++stats.pixels;
            stats.matching += same(a.at(x, y), b.at(x, y));
        }
    }
    return stats;
}

} // namespace

MatchStats snappedMatch(const RgbImage& a, const RgbImage& b, const std::vector<std::uint8_t>& mask,
                        const std::vector<glm::u8vec3>& palette, int erodePixels) {
    return countMatching("snappedMatch", a, b, mask, erodePixels, [&](glm::u8vec3 p, glm::u8vec3 q) {
        return nearestPaletteIndex(p, palette) == nearestPaletteIndex(q, palette);
    });
}

MatchStats closeMatch(const RgbImage& a, const RgbImage& b, const std::vector<std::uint8_t>& mask, int erodePixels,
                      int levels) {
    return countMatching("closeMatch", a, b, mask, erodePixels, [&](glm::u8vec3 p, glm::u8vec3 q) {
        return glm::all(glm::lessThanEqual(glm::abs(glm::ivec3(p) - glm::ivec3(q)), glm::ivec3(levels)));
    });
}

std::vector<std::uint8_t> erode(const std::vector<std::uint8_t>& mask, int width, int height, int pixels) {
    if (mask.size() != static_cast<std::size_t>(width) * height)
        throw std::invalid_argument("erode: mask is not width * height");
    std::vector<std::uint8_t> out(mask.size());
    std::transform(mask.begin(), mask.end(), out.begin(), [](std::uint8_t m) { return m != 0; });
    if (pixels <= 0) return out;
    // A square is a row segment times a column segment, so two 1-D passes do it.
    return erodeLine(erodeLine(out, width, height, pixels, true), width, height, pixels, false);
}

std::vector<std::uint8_t> invert(const std::vector<std::uint8_t>& mask) {
    std::vector<std::uint8_t> out(mask.size());
    std::transform(mask.begin(), mask.end(), out.begin(), [](std::uint8_t m) { return m == 0; });
    return out;
}

bool writeDebugImage(const std::string& path, const RgbImage& image) {
    const bool png = path.size() >= 4 && path.compare(path.size() - 4, 4, ".png") == 0;
    return png ? writePng(path, image) : writePpm(path, image);
}

int countSpeckles(const RgbImage& image, const std::vector<std::uint8_t>& mask, int threshold) {
    if (mask.size() != std::size_t(image.width) * std::size_t(image.height))
        throw std::invalid_argument("countSpeckles: mask and image sizes differ");
    const auto differs = [&](glm::u8vec3 a, glm::u8vec3 b) {
        const glm::ivec3 d = glm::abs(glm::ivec3(a) - glm::ivec3(b));
        return std::max({d.x, d.y, d.z}) > threshold;
    };
    int speckles = 0;
    for (int y = 1; y + 1 < image.height; ++y)
        for (int x = 1; x + 1 < image.width; ++x) {
            if (!mask[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]) continue;
            const glm::u8vec3 c = image.at(x, y);
            bool isolated = true;
            for (int dy = -1; dy <= 1 && isolated; ++dy)
                for (int dx = -1; dx <= 1 && isolated; ++dx)
                    if (dx != 0 || dy != 0) isolated = differs(c, image.at(x + dx, y + dy));
            speckles += isolated;
        }
    return speckles;
}

std::size_t differingBytes(const RgbImage& a, const RgbImage& b) {
    if (a.rgb.size() != b.rgb.size()) return std::max(a.rgb.size(), b.rgb.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) n += a.rgb[i] != b.rgb[i];
    return n;
}

} // namespace dimple::test
