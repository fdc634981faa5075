#pragma once
// Denting the mirror by hand: crater, undo, redo, reset and save commands
// on the renderer's normal map, each an EditCommand through the one
// render::SurfaceEdits::apply. Also places the craters the command line asks
// for, so `dimple render` and the window agree.

#include "app/autosave.h"
#include "app/save_guard.h"
#include "render/frame.h"
#include "render/renderer.h"
#include "render/surface_edits.h"
#include "sim/crater.h"
#include "sim/mesh_bvh.h"

#include <optional>
#include <string>
#include <vector>

namespace dimple::app {

struct CraterSize {
    float radiusM = kDefaultCraterRadiusM;
    float depthM = kDefaultCraterDepthM;
};

// The crater `--crater X,Y,Z` presses: where the ray from the mirror's
// centre along `direction` (world space) leaves its surface. Fails, naming
// the direction, when it never does.
Result<edit::Press> craterFromCentre(const render::Renderer& renderer, const Scene& scene, glm::vec3 direction,
                                     CraterSize size);
// Presses those craters through `edits`, in order; fails at the first that
// never meets the mirror.
Status pressCraters(render::SurfaceEdits& edits, const render::Renderer& renderer, const Scene& scene,
                    const std::vector<glm::vec3>& directions, CraterSize size);

// Where Ctrl+S writes: --save-normal-map, else the map's own file, else
// normal_map.png here (the built-in flat map has no file).
inline constexpr const char* kDefaultSavePath = "normal_map.png";
std::string editSavePath(const std::string& saveOption, const std::string& loadedPath);

// Where the editor's autosave lives (app/autosave.h). The default, an empty
// directory, keeps it beside the save path.
struct AutosavePlace {
    std::string directory;  // autosaveDirectory()
    std::string origin;     // the map's file; empty: the built-in flat map
    std::string workingDir; // what a relative origin is relative to
};

class SurfaceEditor {
public:
    // The renderer must outlive the editor.
    SurfaceEditor(render::Renderer& renderer, std::string savePath, CraterSize size, AutosavePlace place = {});

    // The command line's craters (pressCraters), through the history.
    Status pressCraters(const Scene& scene, const std::vector<glm::vec3>& directions);
    // Any edit (a shot's crater, say), through the same undoable history.
    // False when it changed nothing.
    bool apply(const EditCommand& command) { return edits_.apply(command); }
    // See render::SurfaceEdits::setFenced: on while the panel shows times.
    void setTimed(bool timed) { edits_.setFenced(timed); }
    std::optional<double> lastCraterMs() const { return edits_.lastPressMs(); }
    // What Space presses now; shots scale from it.
    CraterSize craterSize() const { return size_; }
    void setCraterSize(CraterSize size) { size_ = size; }
    // +/-: scales the radius by the factor, and the depth with it so that
    // the crater keeps its shape and its slopes.
    void scaleCrater(float factor);

    // The editing commands, whether a key or a button gave them. Each of
    // save and saveAs prints where it wrote, or the error; the edits stay.
    // They write through `files`, which keeps the previous version of a
    // file this session did not write (app/save_guard.h); asking first is
    // the caller's part.
    // A crater where the crosshair (the camera's forward ray) first meets
    // the mirror; false on a miss.
    bool pressAtCrosshair(const Scene& scene, const render::CameraPose& camera);
    // The first mirror's history until issue 18's one history across mirrors.
    bool undo() { return edits_.apply(edit::Undo{0}); }
    bool redo() { return edits_.apply(edit::Redo{0}); }
    // Every mirror.
    void reset();
    Status save(SaveGuard& files) { return saveAs(savePath_, files); }
    Status saveAs(const std::string& path, SaveGuard& files);
    const std::string& savePath() const { return savePath_; }
    // The file the map was loaded from or last saved to; empty while it is
    // the built-in flat map, never saved.
    const std::string& origin() const { return place_.origin; }
    std::size_t undoSteps() const { return edits_.undoSteps(0); }
    std::size_t redoSteps() const { return edits_.redoSteps(0); }
    // Edits the map's file lacks: made since it was loaded or last saved.
    bool unsaved() const { return edits_.state(0) != savedState_; }
    // The map as it is now counts as the start: the command line's craters,
    // which the same command line presses again, are not unsaved work.
    void takeAsStart() { savedState_ = edits_.state(0); }

    // Where unsaved edits are kept (app/autosave.h).
    const std::string& autosavePath() const { return autosave_.path(); }
    // Moves an autosave from the old place beside the save path, then puts
    // the edits the autosave holds on the map, as one undoable step.
    // Returns what happened for the person to read: a file that cannot be
    // read, or holds edits of another map (its tEXt names the map it was
    // made from), is left as it is, and becomes foreignAutosave().
    struct Note {
        std::string text;
        bool error;
    };
    std::vector<Note> restoreAutosave(int maxTextureSize);

    // An autosave at autosavePath() that is not this map's: while it is
    // there, unsaved edits are not autosaved, and the person is told what
    // they can do about it.
    struct ForeignAutosave {
        std::string path, why;
        bool recoverable; // a map of this size: recoverForeignAutosave can put it on
    };
    const std::optional<ForeignAutosave>& foreignAutosave() const { return foreign_; }
    // Puts the whole map the autosave holds on this one, as one undoable
    // step, since the person asked for it: the tEXt check is for restoring
    // without asking. The autosave then holds this map's edits.
    Status recoverForeignAutosave(int maxTextureSize);
    // Deletes it, since the person asked to; autosaving goes on.
    Status discardForeignAutosave();
    // Once a frame: writes the autosave when due, off this thread.
    void tickAutosave(AutosaveClock::time_point now);
    // Before the editor goes: makes sure the autosave holds every unsaved
    // edit (true when it had to write), or says why it cannot.
    Result<bool> keepUnsaved();

private:
    Autosave::Download download() const;
    std::string unfit(const NormalMapImage& image) const;
    void decline(const std::string& path, const std::string& why, bool recoverable);
    void followSaved(const std::string& path);

    const render::Renderer& renderer_;
    render::SurfaceEdits edits_;
    std::string savePath_;
    CraterSize size_;
    std::uint64_t savedState_;
    // Names the map the edits start from (NormalMap::uploadedName), or the
    // file last saved as a later load will read it, written into the
    // autosave so that it is restored onto that map only.
    std::string base_;
    AutosavePlace place_;
    Autosave autosave_;
    std::optional<ForeignAutosave> foreign_;
};

} // namespace dimple::app
