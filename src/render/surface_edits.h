#pragma once
// The mirrors' surfaces as a person edits them: every EditCommand (a crater,
// undo, redo, reset to the map as loaded, a whole new map) goes through
// apply(), whoever gave it. With history, every step keeps, on the GPU, the
// texels it overwrote, so undo and redo put back exactly what was there, bit
// for bit. Without (`render`, `bench`), the same steps change the same texels
// and keep nothing: no copy of the map as loaded, no undo.

#include "render/crater_stamp.h"
#include "render/normal_map.h"
#include "render/renderer.h"
#include "render/texel_patch.h"
#include "sim/edit_command.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace dimple::render {

enum class History { Kept, None };

struct EditLimits {
    // Steps undo can go back, per mirror; the oldest are forgotten first.
    std::size_t maxSteps = 100;
    // GPU memory the kept texels may use, per mirror. A crater keeps its
    // footprint (tens of KB at the default size), a reset the whole map; a
    // step larger than the whole budget is done but cannot be undone.
    std::size_t maxBytes = std::size_t(256) << 20;
};

class SurfaceEdits {
public:
    // One surface for each of the renderer's mirrors, each starting from the
    // map it holds now ("as loaded"). The renderer must outlive this, and
    // nothing else may write its maps meanwhile.
    explicit SurfaceEdits(Renderer& renderer, History history = History::Kept, EditLimits limits = {});

    // False when it changed nothing: a crater that touched no triangle, or
    // nothing to undo or redo (always so without history, as is a reset).
    bool apply(const EditCommand& command);

    // Fenced, each press is timed (the panel shows it); unfenced, presses
    // do not stall the pipeline, and the last press has no time.
    void setFenced(bool fenced) { fenced_ = fenced; }
    std::optional<double> lastPressMs() const { return lastPressMs_; }
    // Texels the last press rewrote, on whichever mirror: what its cost follows.
    long long lastPressTexels() const { return lastPressTexels_; }

    std::size_t mirrorCount() const { return surfaces_.size(); }
    std::size_t undoSteps(std::size_t mirror) const { return surfaces_.at(mirror).undo.size(); }
    std::size_t redoSteps(std::size_t mirror) const { return surfaces_.at(mirror).redo.size(); }
    // GPU memory the history holds over all mirrors: the maps as loaded and
    // every step's texels. None without history.
    std::size_t historyBytes() const;

    // Names a map's contents: each press, reset or replace makes a new
    // state, and undo and redo return to the state they restore. Equal
    // states, equal texels; how the editor knows what is unsaved.
    std::uint64_t state(std::size_t mirror) const { return surfaces_.at(mirror).state; }

    // saveNormalMap: atomic, so a failure leaves any file at `path` as it was
    // and the edits as they are.
    Status save(std::size_t mirror, const std::string& path) const;

    const NormalMap& map(std::size_t mirror) const { return *surfaces_.at(mirror).map; }

private:
    // A patch and the state putting it back returns to.
    struct Step {
        TexelPatch patch;
        std::uint64_t state;
    };
    static constexpr std::uint64_t kLoadedState = 0;
    struct Surface {
        Surface(NormalMap& map, const MeshBvh& bvh, History history);
        NormalMap* map;
        CraterStamp stamp;
        TexelPatch loaded;     // empty without history
        std::deque<Step> undo; // newest at the back
        std::deque<Step> redo;
        std::size_t keptBytes = 0;
        std::uint64_t state = kLoadedState;
        std::uint64_t lastState = kLoadedState;
    };

    bool press(Surface& s, const Crater& crater);
    bool reset(Surface& s);
    bool replace(Surface& s, const NormalMapImage& image);
    bool undo(Surface& s);
    bool redo(Surface& s);
    void record(Surface& s, TexelPatch before);
    static Step swap(const Step& step, NormalMap& map, std::uint64_t& state);

    std::vector<Surface> surfaces_;
    History history_;
    EditLimits limits_;
    bool fenced_ = false;
    std::optional<double> lastPressMs_;
    long long lastPressTexels_ = 0;
};

} // namespace dimple::render
