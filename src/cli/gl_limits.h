#pragma once
// Checks of user-supplied sizes against what this GL can do, and of output
// paths before any work is done, so a bad run writes nothing.

#include "core/result.h"

#include <glm/glm.hpp>

#include <string>

namespace dimple::cli {

struct GlLimits {
    int maxTextureSize = 0;
    int maxRenderbufferSize = 0;
    int maxCubeMapSize = 0;
    int maxViewport[2] = {0, 0};
};

GlLimits queryGlLimits(); // needs a current context
Status checkFrameSize(glm::ivec2 size, const GlLimits& limits);
Status checkCubeSize(int size, const GlLimits& limits);

// The directory must exist and be writable; an existing path must be a file.
Status checkOutputPath(const std::string& path);

} // namespace dimple::cli
