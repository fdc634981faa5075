#pragma once
// Output paths are checked before any work is done, so a run that cannot
// write its result fails at once and writes nothing.

#include "core/result.h"

#include <string>

namespace dimple::cli {

// The directory must exist and be writable; an existing path must be a file.
Status checkOutputPath(const std::string& path);

} // namespace dimple::cli
