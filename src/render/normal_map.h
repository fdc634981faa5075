#pragma once
// The mirror's normal map on the GPU: RGBA16F, rgb the tangent-space normal,
// a the accumulated height. Float, so craters compose without the rounding
// an 8-bit target would add at every stamp.

#include "gl/object.h"
#include "scene/normal_map_file.h"

#include <cstdint>
#include <string>

namespace dimple::render {

// What NormalMap::uploadedName says of a map with these texels.
std::string normalMapName(const NormalMapImage& image);

class NormalMap {
public:
    explicit NormalMap(const NormalMapImage& image);

    int width() const { return width_; }
    int height() const { return height_; }
    // For reading. Whatever writes the texels takes writableTexture(), so
    // revision() tells whether anything drawn from the map is out of date.
    GLuint texture() const { return texture_.id(); }
    GLuint writableTexture() {
        ++revision_;
        return texture_.id();
    }
    std::uint64_t revision() const { return revision_; }

    // Replaces the contents; reallocates when the size differs.
    void upload(const NormalMapImage& image);
    // Names what the last upload put there (its size and a hash of its
    // texels): the map an editor starts from, without reading it back.
    const std::string& uploadedName() const { return uploadedName_; }
    // Read back in bands of rows of at most maxBandBytes each: one read of a
    // 16384x8192 map would be 2 GiB, past what GLsizei can say.
    NormalMapImage download(std::size_t maxBandBytes = std::size_t(256) << 20) const;

private:
    void allocate(int width, int height);

    int width_ = 0;
    int height_ = 0;
    gl::Texture texture_;
    std::string uploadedName_;
    std::uint64_t revision_ = 0;
};

} // namespace dimple::render
