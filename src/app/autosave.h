#pragma once
// Unsaved dents survive a crash, a quit and a map dropped over them: they
// are written to the state folder ($XDG_STATE_HOME/dimple), one file per
// map origin (the file the map was loaded from or last saved to), never
// over the map itself. The next editor for that origin puts them back as
// one undoable step (SurfaceEditor::restoreAutosave); saving the map
// deletes the autosave, since the map's own file then holds everything.

#include "core/result.h"
#include "scene/normal_map_file.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <future>
#include <optional>
#include <string>

namespace dimple::app {

using AutosaveClock = std::chrono::steady_clock;

// $XDG_STATE_HOME/dimple, else $HOME/.local/state/dimple; empty when
// neither is set (autosaves then stay beside the map, as they used to).
std::string autosaveDirectory();

// The autosave of the map from `origin`, in `directory`:
// "STEM-HASH.autosave.png", HASH naming the origin's absolute path. An
// empty origin is the built-in flat map, whose dents belong to the folder
// they would be saved in, `workingDir`: "flat-HASH.autosave.png". An empty
// directory gives legacyAutosavePath(savePath).
std::string autosavePathFor(const std::string& directory, const std::string& origin, const std::string& workingDir,
                            const std::string& savePath);

// Where autosaves were kept before the state folder: beside the save path,
// "dir/map.png" -> "dir/map.autosave.png" (a name without ".png" gets
// ".autosave.png" added).
std::string legacyAutosavePath(const std::string& savePath);

// Moves an autosave from the old place to `to`, creating its folder, unless
// one is there already. Returns what it did for the person to read, or
// nothing when there was nothing to move.
std::optional<std::string> migrateAutosave(const std::string& from, const std::string& to);

class Autosave {
public:
    // Writes wait for a quiet spell after the last change, so a burst of
    // shots costs one write, but never longer than kMaxDelay behind the
    // first unwritten change; a failed write is retried after kMaxDelay.
    static constexpr AutosaveClock::duration kQuiet = std::chrono::seconds(2);
    static constexpr AutosaveClock::duration kMaxDelay = std::chrono::seconds(10);

    using Download = std::function<NormalMapImage()>;

    explicit Autosave(std::string path) : path_(std::move(path)) {}
    ~Autosave();
    Autosave(const Autosave&) = delete;
    Autosave& operator=(const Autosave&) = delete;

    const std::string& path() const { return path_; }

    // Once a frame. `state` names the map's contents (SurfaceEdits::state),
    // `unsaved` says the map's file lacks them. When a write is due the map
    // is downloaded here and encoded and written on another thread, so the
    // frame does not wait for zlib and the disk.
    void tick(AutosaveClock::time_point now, std::uint64_t state, bool unsaved, const Download& download);

    // Before the editor goes away, on this thread: unsaved contents are
    // written unless the file already holds them. Returns whether it wrote.
    // Nothing unsaved deletes nothing: an autosave the person undid back
    // to the map may still be what they wanted, and only a save of the map
    // (mapSaved) makes it redundant for sure.
    Result<bool> settle(std::uint64_t state, bool unsaved, const Download& download);

    // The map's file now holds everything: delete ours, then follow the map
    // to its new origin's autosave, `path`.
    void mapSaved(const std::string& path);

    // The file holds `state` (it was just restored from).
    void holds(std::uint64_t state) { fileState_ = state; }
    // A file is there that was not restored (unreadable, or another map's
    // size): it is never overwritten or deleted, so nothing is written, and
    // settle() reports unsaved edits as not kept, giving `why`.
    void block(std::string why) { blocked_ = std::move(why); }
    const std::optional<std::string>& blocked() const { return blocked_; }
    // The person dealt with the file that blocked us: it is gone (discarded),
    // or its contents are on the map and it holds `state` (recovered).
    void discarded() { blocked_.reset(); }
    // Writes `state` over it now: the person chose to take it as ours.
    Status recovered(std::uint64_t state, const Download& download);

private:
    void collect();
    void finish();
    void remove();

    std::string path_;
    std::future<Status> writing_;
    std::uint64_t writingState_ = 0;
    std::optional<std::uint64_t> fileState_; // set while the file is ours
    std::optional<std::string> blocked_;
    std::optional<std::uint64_t> seenState_;
    AutosaveClock::time_point changedAt_, pendingSince_, retryAt_;
    bool pending_ = false;
    bool failed_ = false; // tick() then waits kMaxDelay before trying again
};

} // namespace dimple::app
