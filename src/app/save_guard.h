#pragma once
// Which files the window may replace without asking: those this session
// loaded or wrote itself. Any other file already at a save's path is asked
// about first (the panel's question: overwrite, save as, or cancel). And
// whenever a save replaces bytes this session did not write, those bytes
// are first kept beside the file as NAME.1.png, as Blender keeps .blend1,
// so one answer of "overwrite" can still be taken back.

#include "core/result.h"

#include <cstdint>
#include <set>
#include <span>
#include <string>

namespace dimple::app {

// "dir/map.png" -> "dir/map.1.png": still a .png, so any viewer opens it.
std::string backupPath(const std::string& path);

// The first of "dir/map-2.png", "dir/map-3.png", ... with nothing there:
// what the question offers to save as instead.
std::string freeNameBeside(const std::string& path);

class SaveGuard {
public:
    // The map this session loaded from `path`: saving back needs no question.
    void loaded(const std::string& path);
    // Nothing is at `path`, or this session loaded or wrote what is there.
    bool mayReplace(const std::string& path) const;
    bool wrote(const std::string& path) const;

    // Writes `bytes` to `path` atomically. When a file is there that this
    // session did not write, its bytes first go to backupPath(path), also
    // atomically; if they cannot, nothing is saved and the error says why.
    // A later save of the same file keeps that first backup: it holds the
    // file as it was before this session, which later saves only add to.
    Status write(const std::string& path, std::span<const std::uint8_t> bytes);

private:
    // Absolute and lexically normal, so "map.png" and "./map.png" agree.
    std::set<std::string> loaded_, written_;
};

} // namespace dimple::app
