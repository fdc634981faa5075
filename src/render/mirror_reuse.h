#pragma once
// The mirror's pixels from the last frame, put back instead of shaded again
// when the next frame would draw them from exactly the same inputs: a still
// camera on a still scene, with no face captured again and no crater since.
// The capture skips faces nothing changed in; this skips the mirror's
// shading on the same grounds, and it is most of what the ball costs such a
// frame. The kept texels are copied, colour and depth, so a frame that
// reuses them equals one that shades them, bit for bit.

#include "core/view_math.h"
#include "gl/object.h"
#include "render/uniforms.h"

#include <cstdint>
#include <optional>

namespace dimple::render {

// The main target's formats: the copies need the kept textures to match.
// Colour holds display codes: the passes shade in linear light and
// GL_FRAMEBUFFER_SRGB encodes each write (render/present_pass.h).
inline constexpr GLenum kMainColorFormat = GL_SRGB8_ALPHA8;
inline constexpr GLenum kMainDepthFormat = GL_DEPTH_COMPONENT32F;

// Everything the mirror pass reads. The revisions count changes to the
// environment cube and to the normal map, which the frame cannot compare.
struct MirrorInputs {
    ViewBlock view;
    MirrorBlock mirror;
    glm::ivec2 size{0, 0};
    std::uint64_t environmentRevision = 0;
    std::uint64_t normalMapRevision = 0;
    bool operator==(const MirrorInputs&) const = default;
};

class MirrorReuse {
public:
    // Copies the kept pixels into the main target's colour and depth, if
    // they were drawn from `inputs`; false leaves both untouched.
    bool restore(const MirrorInputs& inputs, GLuint color, GLuint depth) const;
    // Keeps `rect` of the main target, just after the mirror was drawn into
    // it from `inputs`, alone on a cleared target.
    void keep(const MirrorInputs& inputs, PixelRect rect, GLuint color, GLuint depth);

private:
    std::optional<MirrorInputs> kept_;
    PixelRect rect_;
    gl::Texture color_;
    gl::Texture depth_;
    glm::ivec2 capacity_{0, 0};
};

} // namespace dimple::render
