#pragma once
// Hands the frame to the target: the window's back buffer or an offscreen
// image. The main target already holds sRGB codes (GL_FRAMEBUFFER_SRGB
// encodes every write to it, and decodes under blending, which so stays in
// linear light), so this is a copy, not a pass that shades each pixel: on
// llvmpipe the full-screen encode it replaced cost 5 ms at 1280x720.
//
// Tone mapping for HDR environments (#20) comes here: it needs radiance
// above 1, which 8-bit codes cannot hold, so that frame's main target is
// RGBA16F with no encode on write, and this pass draws one full-screen
// triangle that tone-maps and encodes into the target in place of the copy.

#include "gl/object.h"

namespace dimple::render {

class PresentPass {
public:
    // Copies `source`'s colour, width x height from the origin, into the same
    // pixels of `targetFramebuffer`.
    void draw(GLuint source, GLuint targetFramebuffer, int width, int height);
};

} // namespace dimple::render
