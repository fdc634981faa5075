#pragma once
// The mirror's surface as a person edits it: craters pressed into the
// normal map, with undo, redo, reset to the map as loaded, and save. Every
// step keeps, on the GPU, the texels it overwrote, so undo and redo put back
// exactly what was there, bit for bit. Projectile impacts go through here
// too, so they undo like any other crater.

#include "render/crater_stamp.h"
#include "render/normal_map.h"
#include "render/texel_patch.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace dimple::render {

struct EditLimits {
    // Steps undo can go back; the oldest are forgotten first.
    std::size_t maxSteps = 100;
    // GPU memory the kept texels may use. A crater keeps its footprint (tens
    // of KB at the default size), a reset the whole map; a step larger than
    // the whole budget is done but cannot be undone.
    std::size_t maxBytes = std::size_t(256) << 20;
};

class SurfaceEdits {
public:
    // Remembers the map's current contents as "as loaded". The map and the
    // mesh's BVH must outlive this, and nothing else may write the map
    // meanwhile.
    SurfaceEdits(NormalMap& map, const MeshBvh& mirror, EditLimits limits = {});

    // False when the crater touched nothing (nothing to undo either).
    bool press(const Crater& crater);
    // Fenced, each press is timed (the panel shows it); unfenced, presses
    // do not stall the pipeline, and the last press has no time.
    void setFenced(bool fenced) { fenced_ = fenced; }
    std::optional<double> lastPressMs() const { return lastPressMs_; }
    // Each returns false when there was nothing to undo / redo.
    bool undo();
    bool redo();
    // Back to the map as loaded; undoable.
    void reset();

    // The whole map at once (a restored autosave), undoable like a crater.
    // The image must have the map's size.
    void replace(const NormalMapImage& image);

    std::size_t undoSteps() const { return undo_.size(); }
    std::size_t redoSteps() const { return redo_.size(); }

    // Names the map's contents: each press, reset or replace makes a new
    // state, and undo and redo return to the state they restore. Equal
    // states, equal texels; how the editor knows what is unsaved.
    std::uint64_t state() const { return state_; }

    // saveNormalMap: atomic, so a failure leaves any file at `path` as it was
    // and the edits as they are.
    Status save(const std::string& path) const;

    const NormalMap& map() const { return map_; }

private:
    // A patch and the state putting it back returns to.
    struct Step {
        TexelPatch patch;
        std::uint64_t state;
    };

    void record(TexelPatch before);
    static Step swap(const Step& step, NormalMap& map, std::uint64_t& state);

    NormalMap& map_;
    CraterStamp stamp_;
    EditLimits limits_;
    TexelPatch loaded_;
    std::deque<Step> undo_; // newest at the back
    std::deque<Step> redo_;
    std::size_t keptBytes_ = 0;
    static constexpr std::uint64_t kLoadedState = 0;
    std::uint64_t state_ = kLoadedState;
    std::uint64_t lastState_ = kLoadedState;
    bool fenced_ = false;
    std::optional<double> lastPressMs_;
};

} // namespace dimple::render
