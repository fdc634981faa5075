#pragma once
// Checks of user-supplied sizes against what this GL can do, before any
// work is done, so a size the GL cannot take is a usage error that writes
// nothing rather than a failure halfway through.

#include "core/result.h"

#include <glm/glm.hpp>

namespace dimple::gl {

struct Limits {
    int maxTextureSize = 0;
    int maxRenderbufferSize = 0;
    int maxCubeMapSize = 0;
    int maxViewport[2] = {0, 0};
};

Limits queryLimits(); // needs a current context
Status checkFrameSize(glm::ivec2 size, const Limits& limits);
// 0 is auto, which chooses only sizes every GL can make.
Status checkCubeSize(int size, const Limits& limits);

} // namespace dimple::gl
