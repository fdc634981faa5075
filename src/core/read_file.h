#pragma once
// Reading a whole file that a person named, which may be anything: missing,
// a directory, /dev/zero, a multi-gigabyte mistake. The size is checked as
// the bytes arrive, not trusted from the file system, so nothing larger than
// the caller allows is ever held.

#include "core/result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace dimple {

// Errors read "PATH: cannot read: <reason>" or "PATH: file is larger than
// the N bytes allowed".
Result<std::vector<std::uint8_t>> readWholeFile(const std::string& path, std::uint64_t maxBytes);

} // namespace dimple
