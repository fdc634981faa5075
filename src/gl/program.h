#pragma once

#include "gl/object.h"

#include <initializer_list>
#include <string_view>

namespace dimple::gl {

// Links the named stages of shaders/ into a program. The shaders ship inside
// the binary and glslangValidator checked them at build time, so a failure
// here is a driver difference or a bug: it throws with the file names, the
// line and the driver's log, and start-up fails loudly.
Program linkProgram(std::string_view label, std::initializer_list<std::string_view> stageFiles);

} // namespace dimple::gl
