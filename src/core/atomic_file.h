#pragma once
// Saving a file so that a crash, a full disk or a bad path never leaves a
// half-written file behind: the bytes go to a temporary file beside the
// target, which is flushed and then renamed over it. Either the old file or
// the complete new one is at the path, never a mixture.

#include "core/result.h"

#include <cstdint>
#include <span>
#include <string>

namespace dimple {

// Errors read "PATH: cannot save: <reason>"; on failure the file that was at
// PATH (if any) is untouched and no temporary file is left.
// A new file gets the usual permissions (0666 less the umask); replacing a
// file keeps that file's permissions.
Status writeFileAtomic(const std::string& path, std::span<const std::uint8_t> bytes);

struct FileBytes {
    std::string path;
    std::span<const std::uint8_t> bytes;
};

// All or nothing, for a command whose outputs go together (a render and the
// normal map it used): no file is replaced until every one has been written
// in full beside its target. Only a rename failing after another succeeded
// (the temporary files are in the targets' own directories, so this takes a
// file system failing between two renames) leaves some files replaced.
Status writeFilesAtomic(std::span<const FileBytes> files);

} // namespace dimple
