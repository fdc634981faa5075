#include "support/painted_images.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dimple::test {
namespace {

// A fixed hash, so every run and every machine paints the same picture.
float grain(int x, int y) {
    std::uint32_t h = std::uint32_t(x) * 374761393u + std::uint32_t(y) * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return float((h ^ (h >> 16)) & 0xffffu) / 65535.0f;
}

Image16 rgbImage(int width, int height) {
    return Image16{.width = width,
                   .height = height,
                   .channels = 3,
                   .pixels = std::vector<std::uint16_t>(std::size_t(width) * height * 3),
                   .sourceBitDepth = 8};
}

// Rounded to 8 bits, as a painted or photographed file stores it.
void put(Image16& image, int x, int y, glm::vec3 colour) {
    for (int c = 0; c < 3; ++c)
        image.pixels[(std::size_t(y) * image.width + x) * 3 + c] =
            std::uint16_t(std::lround(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f) * 257);
}

glm::vec3 landscape(float u, float v, float noise) {
    const float horizon = 0.45f;
    if (v < horizon) {
        const glm::vec3 sky = glm::mix(glm::vec3(0.25f, 0.45f, 0.8f), glm::vec3(0.75f, 0.82f, 0.9f), v / horizon);
        const float cloud = std::max(0.0f, std::sin(u * 9.0f) * std::sin(v * 23.0f) - 0.4f);
        return glm::mix(sky, glm::vec3(0.95f), std::min(1.0f, cloud * 2.0f));
    }
    const bool building = (u > 0.15f && u < 0.3f && v < 0.62f) || (u > 0.6f && u < 0.7f && v < 0.55f);
    if (building) return glm::vec3(0.22f, 0.21f, 0.24f) + 0.05f * noise;
    const glm::vec3 ground =
        glm::mix(glm::vec3(0.3f, 0.42f, 0.16f), glm::vec3(0.45f, 0.34f, 0.2f), (v - horizon) / (1.0f - horizon));
    return ground + 0.12f * (noise - 0.5f);
}

} // namespace

Image16 photoLikeImage(int width, int height) {
    Image16 image = rgbImage(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            put(image, x, y, landscape((x + 0.5f) / width, (y + 0.5f) / height, grain(x, y)));
    return image;
}

Image16 paintedNormalMap(int width, int height) {
    Image16 image = rgbImage(width, height);
    const glm::vec3 flat(0.5f, 0.5f, 1.0f);
    struct Stroke {
        glm::vec2 centre; // in [0,1]^2 of the image
        float radius;     // in image heights
        float tiltDeg;    // of the normal at the stroke's centre
        float azimuthDeg; // the way it tilts
    };
    const Stroke strokes[] = {{{0.2f, 0.3f}, 0.12f, 60.0f, 0.0f},
                              {{0.5f, 0.6f}, 0.2f, 35.0f, 120.0f},
                              {{0.8f, 0.4f}, 0.08f, 50.0f, 250.0f},
                              {{0.65f, 0.2f}, 0.1f, 20.0f, 300.0f}};
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            glm::vec3 colour = flat;
            for (const Stroke& s : strokes) {
                const glm::vec2 offset((float(x) / width - s.centre.x) * width / height,
                                       float(y) / height - s.centre.y);
                const float r = glm::length(offset) / s.radius;
                if (r >= 1.0f) continue;
                const float tilt = glm::radians(s.tiltDeg), azimuth = glm::radians(s.azimuthDeg);
                const glm::vec3 n(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                                  std::cos(tilt));
                // A soft brush: full strength inside half its radius, fading to nothing at its edge.
                const float strength = glm::smoothstep(1.0f, 0.5f, r);
                colour = glm::mix(colour, n * 0.5f + 0.5f, strength);
            }
            put(image, x, y, colour);
        }
    }
    return image;
}

} // namespace dimple::test
