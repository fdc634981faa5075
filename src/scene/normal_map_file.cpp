#include "scene/normal_map_file.h"

#include "core/atomic_file.h"
#include "scene/png_image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace dimple {
namespace {

constexpr float kMaxSample = 65535.0f;

// The closest an 8-bit file can come to the zero vector is |n| = sqrt(3)/255
// ~ 0.0068 (all channels 127 or 128): anything this short has no direction.
constexpr float kShortestNormal = 0.01f;

glm::vec3 unitOrUp(glm::vec3 n) {
    const float length = glm::length(n);
    if (!(length >= kShortestNormal) || !std::isfinite(length)) return {0.0f, 0.0f, 1.0f};
    return n / length;
}

glm::vec3 storedVector(glm::ivec3 samples) { return glm::vec3(samples) * (2.0f / kMaxSample) - 1.0f; }
glm::vec3 decodeNormal(glm::ivec3 samples) { return unitOrUp(storedVector(samples)); }

// [0,1] to the nearest 16-bit level; NaN goes to 0.
int toSample(float unit) {
    if (!(unit > 0.0f)) return 0;
    if (!(unit < 1.0f)) return 65535;
    return static_cast<int>(std::lround(unit * kMaxSample));
}

glm::ivec3 nearestSamples(glm::vec3 unit) {
    const glm::vec3 c = unit * 0.5f + 0.5f;
    return {toSample(c.x), toSample(c.y), toSample(c.z)};
}

// Exactly what saving a loaded texel computes, so a stable vector is written
// back bit for bit.
bool isStable(glm::ivec3 samples) { return nearestSamples(unitOrUp(decodeNormal(samples))) == samples; }

// Rounding each component is not enough for a stable file: loading
// normalises, and for some quantised vectors that moves a component by more
// than half a step, so a second save would differ (about 2% of random unit
// vectors). Then take the nearest neighbour, at most one step away in each
// component, that survives load and save; one was found for each of 2*10^7
// random vectors tried.
glm::ivec3 quantiseNormal(glm::vec3 n) {
    const glm::vec3 unit = unitOrUp(n);
    const glm::ivec3 nearest = nearestSamples(unit);
    if (isStable(nearest)) return nearest;
    const glm::vec3 target = (unit * 0.5f + 0.5f) * kMaxSample;
    glm::ivec3 best = nearest;
    float bestDistance = std::numeric_limits<float>::infinity();
    for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 candidate = nearest + glm::ivec3(dx, dy, dz);
                if (glm::any(glm::lessThan(candidate, glm::ivec3(0))) ||
                    glm::any(glm::greaterThan(candidate, glm::ivec3(65535))) || !isStable(candidate))
                    continue;
                const glm::vec3 offset = glm::vec3(candidate) - target;
                const float distance = glm::dot(offset, offset);
                if (distance < bestDistance) {
                    best = candidate;
                    bestDistance = distance;
                }
            }
        }
    }
    return best;
}

// What a file that is not a normal map (a photo, a height map saved as RGB)
// gives away, counted on the vectors as stored, before they are normalised.
// Each threshold leaves room for what people make on purpose:
// - Inward: a tangent-space normal points out of the surface, so a painted,
//   baked or dented map has no texel with z < 0 but rounding at the horizon;
//   such a rounding is a level or two below 128 (z ~ -0.008 at 8 bits), so
//   only z below -0.02 counts. A photo has about half its texels there.
// - Length: blending unit normals in colour space, as a soft brush or a blur
//   does, shortens them to cos(a/2) for two normals a apart, and only a 90
//   degree blend reaches 0.7; rounding moves a length by under 0.01.
// - More than a tenth of the texels must be wrong before it says so: a
//   painted map's stray strokes stay well under that.
// - Shape: the ball's longitude spans twice its latitude; a 1% stretch is
//   too small to see, so only a ratio off 2:1 by more than that is named.
constexpr float kInwardZ = -0.02f;
constexpr float kShortest = 0.7f, kLongest = 1.3f;
constexpr double kSuspectShare = 0.1;
constexpr double kAspectSlack = 0.01;

struct Suspicion {
    std::size_t texels = 0, inward = 0, offLength = 0;

    void count(glm::vec3 stored) {
        ++texels;
        inward += stored.z < kInwardZ;
        const float length = glm::length(stored);
        offLength += !(length >= kShortest && length <= kLongest);
    }
};

std::string warningFor(const std::string& path, const Suspicion& s, int width, int height) {
    std::vector<std::string> doubts;
    const auto share = [&](std::size_t n) { return double(n) / double(std::max<std::size_t>(s.texels, 1)); };
    if (share(s.inward) > kSuspectShare)
        doubts.push_back(fmt::format("{:.0f}% of its texels point inward (z < 0)", 100.0 * share(s.inward)));
    if (share(s.offLength) > kSuspectShare)
        doubts.push_back(fmt::format("{:.0f}% have lengths far from 1 (under {} or over {})",
                                     100.0 * share(s.offLength), kShortest, kLongest));
    const std::string picture = doubts.empty() ? "" : "looks like a picture, not a normal map: ";
    if (std::abs(double(width) / height / 2.0 - 1.0) > kAspectSlack)
        doubts.push_back(
            fmt::format("it is {}x{}, and the sphere wants a 2:1 map (it is stretched to fit)", width, height));
    if (doubts.empty()) return {};
    std::string text = path + ": " + picture;
    for (std::size_t i = 0; i < doubts.size(); ++i) text += (i ? "; " : "") + doubts[i];
    return text + "; loaded as it is";
}

std::string channelDescription(int channels) {
    return channels == 1 ? "1 channel (grey)" : std::to_string(channels) + " channels (grey and alpha)";
}

} // namespace

Result<NormalMapImage> loadNormalMap(const std::string& path, int maxTextureSize) {
    PngLimits limits;
    limits.maxDimension = maxTextureSize;
    Result<Image16> read = readPng(path, limits);
    if (!read) return read.error();
    const Image16& image = *read;
    if (image.channels != 3 && image.channels != 4)
        return Error{path + ": has " + channelDescription(image.channels) + "; a normal map needs RGB or RGBA"};
    if (image.width < 4 || image.height < 2)
        return Error{path + ": image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " pixels; a normal map needs at least 4x2"};

    NormalMapImage map;
    map.width = image.width;
    map.height = image.height;
    map.text = image.text;
    map.texels.resize(std::size_t(map.width) * map.height);
    const auto channels = static_cast<std::size_t>(image.channels);
    Suspicion suspicion;
    for (int y = 0; y < image.height; ++y) {
        // The file's top row is the texture's last.
        const std::uint16_t* in = image.pixels.data() + std::size_t(y) * image.width * channels;
        glm::vec4* out = map.texels.data() + std::size_t(image.height - 1 - y) * image.width;
        for (int x = 0; x < image.width; ++x, in += channels) {
            const float height = channels == 4 ? float(in[3]) / kMaxSample - 0.5f : 0.0f;
            const glm::vec3 stored = storedVector({in[0], in[1], in[2]});
            suspicion.count(stored);
            out[x] = glm::vec4(unitOrUp(stored), height);
        }
    }
    map.warning = warningFor(path, suspicion, map.width, map.height);
    return map;
}

NormalMapImage flatNormalMap(int width, int height) {
    NormalMapImage map;
    map.width = width;
    map.height = height;
    map.texels.assign(std::size_t(width) * height, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
    return map;
}

Status saveNormalMap(const std::string& path, const NormalMapImage& map) {
    const auto bytes = encodeNormalMap(path, map);
    if (!bytes) return bytes.error();
    return writeFileAtomic(path, *bytes);
}

Result<std::vector<std::uint8_t>> encodeNormalMap(const std::string& path, const NormalMapImage& map) {
    if (map.width <= 0 || map.height <= 0 || map.texels.size() != std::size_t(map.width) * map.height)
        return Error{path + ": cannot save: the normal map's texels do not fill its " + std::to_string(map.width) +
                     "x" + std::to_string(map.height) + " size"};
    Image16 image;
    image.width = map.width;
    image.height = map.height;
    image.channels = 4;
    image.text = map.text;
    image.pixels.resize(map.texels.size() * 4);
    std::uint16_t* out = image.pixels.data();
    for (int y = map.height - 1; y >= 0; --y) {
        const glm::vec4* row = map.texels.data() + std::size_t(y) * map.width;
        for (int x = 0; x < map.width; ++x, out += 4) {
            const glm::ivec3 normal = quantiseNormal(glm::vec3(row[x]));
            out[0] = static_cast<std::uint16_t>(normal.x);
            out[1] = static_cast<std::uint16_t>(normal.y);
            out[2] = static_cast<std::uint16_t>(normal.z);
            out[3] = static_cast<std::uint16_t>(toSample(row[x].w + 0.5f));
        }
    }
    return encodePngFile(path, image, 16);
}

} // namespace dimple
