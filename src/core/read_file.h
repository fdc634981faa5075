#pragma once
// Reading a whole file that a person named, which may be anything: missing,
// a directory, /dev/zero, a multi-gigabyte mistake. The size is checked as
// the bytes arrive, not trusted from the file system, so nothing larger than
// the caller allows is ever held.

#include "core/result.h"

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace dimple {

// Errors read "PATH: cannot read: <reason>" or "PATH: file is larger than
// the N bytes allowed". Devices are refused unread. A FIFO (a named pipe, or
// a shell's <(command)) is read to its end once something comes through it;
// one nothing comes through within pipeWait is refused rather than waited on.
Result<std::vector<std::uint8_t>> readWholeFile(const std::string& path, std::uint64_t maxBytes,
                                                std::chrono::milliseconds pipeWait = std::chrono::seconds(10));

} // namespace dimple
