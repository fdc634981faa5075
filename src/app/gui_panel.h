#pragma once
// What ImGui shows: the panel (Tab), the help overlay (F1) and short notes
// such as "saved a screenshot". Drawing only reads and edits the values it
// is given; buttons come back as commands, like keys.

#include "app/commands.h"
#include "app/surface_editor.h"
#include "render/frame.h"
#include "sim/projectiles.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace dimple::app {

// The knobs the panel turns; the window applies what changed.
struct PanelValues {
    render::MirrorView mirrorView = render::MirrorView::Shaded;
    ReflectionMode reflections = ReflectionMode::Corrected;
    float tint = 1.0f;
    bool autoCubeSize = true;
    bool recaptureEverything = false; // the cube's update policy: off, only what changed
    int fixedCubeSize = 256;
    int samples = 4; // supersampling, one of kSampleCounts
    CraterSize craterSize;
    float projectileSpeed = kDefaultProjectileSpeed;
    float gravity = kStandardGravity;
};

// What the panel shows but does not change.
struct PanelReadout {
    const render::FrameStats& stats;
    std::optional<double> lastCraterMs;
    std::size_t undoSteps, redoSteps;
    const std::string& savePath;
    bool unsaved;
    const std::string& autosavePath;
    const std::optional<SurfaceEditor::ForeignAutosave>& foreignAutosave;
    const std::string& offeredMap; // an earlier session's map that L loads; empty: none
    glm::vec3 cameraPosition, cameraTarget;
};

class GuiPanel {
public:
    bool panelOpen = false;
    bool helpOpen = false;

    // Milliseconds the last frame took, for the graph, and whether F9 was
    // recording it: the panel shows the frame time with and without.
    void recordFrameTime(float ms, bool recording = false);
    // Shown on screen for a few seconds (and printed by the caller).
    void note(std::string text, bool error, double nowS);
    // Remembered in the path fields, for the next load.
    void setPaths(const std::string& normalMap, const std::string& scene);

    // The modal question before a save replaces `path`, a file this session
    // did not load or write: overwrite, save as (`suggestion`, editable), or
    // cancel. It shows whether or not the panel is open.
    void ask(std::string path, const std::string& suggestion);
    void closeQuestion() { asked_.reset(); }
    const std::optional<std::string>& asked() const { return asked_; }
    std::string saveAsAnswer() const { return answerPath_.data(); }

    // Between Gui::beginFrame and endFrame.
    std::vector<Command> draw(PanelValues& values, const PanelReadout& readout, double nowS);

private:
    void drawStats(const PanelReadout& readout);
    void drawView(PanelValues& values, const render::FrameStats& stats);
    void drawEdits(PanelValues& values, const PanelReadout& readout, std::vector<Command>& out);
    void drawFiles(const PanelReadout& readout, std::vector<Command>& out);
    void drawCamera(const PanelReadout& readout, std::vector<Command>& out);
    void drawNote(double nowS) const;
    void drawQuestion(std::vector<Command>& out);
    static void drawNotice(const PanelReadout& readout);
    static void drawForeignAutosave(const SurfaceEditor::ForeignAutosave& foreign, std::vector<Command>& out);

    static constexpr int kGraphFrames = 120;
    // Running means (the last second or so) of frames not recorded and recorded; 0: none yet.
    float plainMs_ = 0.0f, recordingMs_ = 0.0f;
    std::array<float, kGraphFrames> frameMs_{};
    int graphHead_ = 0;
    std::string note_;
    bool noteIsError_ = false;
    double noteUntilS_ = -1.0;
    std::string lastError_;
    std::array<char, 1024> normalMapPath_{};
    std::array<char, 1024> scenePath_{};
    std::array<char, 1024> saveAsPath_{};
    std::optional<std::string> asked_;
    std::array<char, 1024> answerPath_{};
};

// The overlay F1 shows: every key and mouse action.
void drawHelp();

// While F9 records: a red dot and the time recorded, top right, drawn after
// the frame was read back, so not in the clip.
void drawRecordingBadge(double elapsedS, int dropped);

} // namespace dimple::app
