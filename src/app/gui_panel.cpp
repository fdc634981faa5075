#include "app/gui_panel.h"

#include "core/sample_pattern.h"
#include <fmt/format.h>

#include <imgui.h>

#include <algorithm>
#include <cfloat>

namespace dimple::app {

namespace {

constexpr double kNoteS = 4.0;
const ImVec4 kErrorColour{1.0f, 0.45f, 0.4f, 1.0f};

const char* const kHelp[][2] = {
    {"Mouse", "look around (while the cursor is captured)"},
    {"W A S D", "move forward, left, back, right"},
    {"Q / E", "move down / up"},
    {"Shift", "move faster"},
    {"Left button", "shoot a projectile that dents the mirror"},
    {"Right button, Alt", "capture / free the cursor (free it to use the panel)"},
    {"Space", "press a crater where the crosshair meets the mirror"},
    {"+ / -", "grow / shrink the next crater"},
    {"Ctrl+Z", "undo a crater"},
    {"Ctrl+Shift+Z", "redo"},
    {"R", "reset the mirror to the map as loaded"},
    {"Ctrl+S", "save the normal map (asks before replacing a file this window did not load or save)"},
    {"O / A / Esc", "when asked: overwrite (keeping the old file as NAME.1.png) / save as / cancel"},
    {"L", "load the normal_map.png an earlier session left here (offered at start)"},
    {"Ctrl+R / Ctrl+D", "recover / discard an autosave that was not restored"},
    {"N", "show the mirror's normals"},
    {"C", "centre / corrected reflections"},
    {"Tab", "show / hide the panel"},
    {"F1", "show / hide this help"},
    {"F9", "start / stop recording the window to dimple-YYYYMMDD-HHMMSS.mp4 (30 fps)"},
    {"F12", "save a screenshot of the scene (no panel, help or notes) in the current directory"},
    {"Shift+F12", "save a screenshot of the window as it looks, panel, help and notes included"},
    {"Home", "put the camera back where it started"},
    {"P", "print the camera as --camera-position/--camera-target flags"},
    {"Drop a .png", "load it as the normal map"},
    {"Drop a .json, .glb or .gltf", "load it as the scene (a glTF keeps the ball's dents)"},
    {"Escape", "quit (settings are remembered)"},
};

void copyInto(std::array<char, 1024>& field, const std::string& text) {
    const std::size_t n = std::min(text.size(), field.size() - 1);
    std::copy_n(text.begin(), n, field.begin());
    field[n] = '\0';
}

} // namespace

void GuiPanel::recordFrameTime(float ms, bool recording) {
    frameMs_[std::size_t(graphHead_)] = ms;
    graphHead_ = (graphHead_ + 1) % kGraphFrames;
    // About a second of frames at 60 fps: steady enough to read, quick to follow.
    constexpr float kWeight = 1.0f / 60.0f;
    float& mean = recording ? recordingMs_ : plainMs_;
    mean = mean == 0.0f ? ms : mean + kWeight * (ms - mean);
}

void GuiPanel::note(std::string text, bool error, double nowS) {
    if (error) lastError_ = text;
    note_ = std::move(text);
    noteIsError_ = error;
    noteUntilS_ = nowS + kNoteS;
}

void GuiPanel::ask(std::string path, const std::string& suggestion) {
    asked_ = std::move(path);
    copyInto(answerPath_, suggestion);
}

void GuiPanel::setPaths(const std::string& normalMap, const std::string& scene) {
    copyInto(normalMapPath_, normalMap);
    copyInto(scenePath_, scene);
}

std::vector<Command> GuiPanel::draw(PanelValues& values, const PanelReadout& readout, double nowS) {
    std::vector<Command> out;
    if (helpOpen) drawHelp();
    drawNote(nowS);
    drawNotice(readout);
    drawQuestion(out);
    if (!panelOpen) return out;
    ImGui::SetNextWindowPos({10, 10}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize({370, 0}, ImGuiCond_FirstUseEver);
    if (ImGui::Begin("dimple", &panelOpen)) {
        ImGui::TextDisabled("Tab hides this, F1 lists the keys");
        drawStats(readout);
        drawView(values, readout.stats);
        drawEdits(values, readout, out);
        drawFiles(readout, out);
        drawCamera(readout, out);
        if (!lastError_.empty()) ImGui::TextColored(kErrorColour, "%s", lastError_.c_str());
    }
    ImGui::End();
    return out;
}

void GuiPanel::drawStats(const PanelReadout& r) {
    const float ms = frameMs_[std::size_t((graphHead_ + kGraphFrames - 1) % kGraphFrames)];
    ImGui::Text("%.0f FPS  (%.2f ms)", ms > 0.0f ? 1000.0f / ms : 0.0f, ms);
    ImGui::PlotLines("##frame", frameMs_.data(), kGraphFrames, graphHead_, "frame ms", 0.0f, FLT_MAX, {0, 50});
    if (recordingMs_ > 0.0f) ImGui::Text("frame %.2f ms, %.2f ms while recording (F9)", plainMs_, recordingMs_);
    const render::PassTimes& t = r.stats.ms;
    ImGui::Text("capture %.2f  main %.2f  mirror %.2f", t.capture, t.main, t.mirror);
    // Craters come now and then: the last one's time, not this frame's.
    if (r.lastCraterMs)
        ImGui::Text("present %.2f ms  last crater %.2f ms", t.present, *r.lastCraterMs);
    else
        ImGui::Text("present %.2f ms  (no crater timed)", t.present);
    ImGui::Text("%d draw calls", r.stats.drawCalls);
    ImGui::Text("%d cube faces captured", r.stats.captureFaces);
    ImGui::TextUnformatted(r.stats.mirrorReused ? "mirror: last frame's (nothing it shows changed)" : "mirror: shaded");
}

void GuiPanel::drawView(PanelValues& v, const render::FrameStats& stats) {
    if (!ImGui::CollapsingHeader("Mirror", ImGuiTreeNodeFlags_DefaultOpen)) return;
    int mode = v.reflections == ReflectionMode::Centre ? 0 : 1;
    ImGui::RadioButton("centre", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("corrected reflections (C)", &mode, 1);
    v.reflections = mode == 0 ? ReflectionMode::Centre : ReflectionMode::Corrected;
    bool normals = v.mirrorView == render::MirrorView::Normals;
    ImGui::Checkbox("normals view (N)", &normals);
    v.mirrorView = normals ? render::MirrorView::Normals : render::MirrorView::Shaded;
    ImGui::SliderFloat("tint", &v.tint, 0.0f, 4.0f);
    ImGui::Checkbox("auto cube size", &v.autoCubeSize);
    ImGui::SameLine();
    ImGui::Text("now %d", stats.cubeSize);
    if (!v.autoCubeSize) ImGui::SliderInt("cube size", &v.fixedCubeSize, 16, 2048);
    // The cube's update policy: off, only the texels that changed are drawn
    // again; on, all six faces every frame, to see what that saves.
    ImGui::Checkbox("recapture every face each frame", &v.recaptureEverything);
    // Supersampling. Each sample draws the frame again (all but the capture): the frame
    // time above shows what the choice costs.
    static constexpr const char* kSampleNames[] = {"off", "2x", "4x", "8x", "16x"};
    int chosen = int(std::ranges::find(kSampleCounts, v.samples) - std::begin(kSampleCounts));
    if (ImGui::Combo("anti-aliasing", &chosen, kSampleNames, IM_ARRAYSIZE(kSampleNames)))
        v.samples = kSampleCounts[chosen];
}

void GuiPanel::drawEdits(PanelValues& v, const PanelReadout& r, std::vector<Command>& out) {
    if (!ImGui::CollapsingHeader("Craters", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::SliderFloat("radius m (+/-)", &v.craterSize.radiusM, 0.01f, 1.0f);
    ImGui::SliderFloat("depth m", &v.craterSize.depthM, 0.001f, 0.3f);
    if (ImGui::Button("crater (Space)")) out.push_back({Action::Crater});
    ImGui::SameLine();
    if (ImGui::Button("undo")) out.push_back({Action::Undo});
    ImGui::SameLine();
    if (ImGui::Button("redo")) out.push_back({Action::Redo});
    ImGui::SameLine();
    if (ImGui::Button("reset (R)")) out.push_back({Action::Reset});
    ImGui::TextDisabled("%zu to undo, %zu to redo", r.undoSteps, r.redoSteps);
    // Where unsaved dents are kept meanwhile, so nobody wonders.
    if (r.unsaved)
        ImGui::TextDisabled("unsaved edits (autosave: %s)", r.autosavePath.c_str());
    else
        ImGui::TextDisabled("no unsaved edits");
    if (r.foreignAutosave) drawForeignAutosave(*r.foreignAutosave, out);
    if (ImGui::Button("save (Ctrl+S)")) out.push_back({Action::Save});
    ImGui::SameLine();
    ImGui::TextDisabled("%s", r.savePath.c_str());
    ImGui::InputText("##saveas", saveAsPath_.data(), saveAsPath_.size());
    ImGui::SameLine();
    if (ImGui::Button("save as") && saveAsPath_[0]) out.push_back({Action::SaveAs, saveAsPath_.data()});
    if (!ImGui::CollapsingHeader("Projectiles")) return;
    ImGui::SliderFloat("speed m/s", &v.projectileSpeed, 1.0f, 100.0f);
    ImGui::SliderFloat("gravity m/s2", &v.gravity, 0.0f, 30.0f);
}

void GuiPanel::drawForeignAutosave(const SurfaceEditor::ForeignAutosave& foreign, std::vector<Command>& out) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s was not restored: %s. Unsaved edits are not autosaved while it is there.",
                       foreign.path.c_str(), foreign.why.c_str());
    ImGui::PopTextWrapPos();
    if (foreign.recoverable) {
        if (ImGui::Button("recover it onto this map (Ctrl+R)")) out.push_back({Action::RecoverAutosave});
        ImGui::SameLine();
    }
    if (ImGui::Button("discard it (Ctrl+D)")) out.push_back({Action::DiscardAutosave});
}

void GuiPanel::drawFiles(const PanelReadout& r, std::vector<Command>& out) {
    if (!ImGui::CollapsingHeader("Files", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (!r.offeredMap.empty()) {
        const std::string label = "load " + r.offeredMap + ", left by an earlier session (L)";
        if (ImGui::Button(label.c_str())) out.push_back({Action::LoadOffered});
    }
    ImGui::TextDisabled("or drop a .png, .json, .glb or .gltf on the window");
    ImGui::InputText("##map", normalMapPath_.data(), normalMapPath_.size());
    ImGui::SameLine();
    if (ImGui::Button("load normal map") && normalMapPath_[0])
        out.push_back({Action::LoadNormalMap, normalMapPath_.data()});
    ImGui::InputText("##scene", scenePath_.data(), scenePath_.size());
    ImGui::SameLine();
    if (ImGui::Button("load scene") && scenePath_[0]) out.push_back({Action::LoadScene, scenePath_.data()});
}

void GuiPanel::drawCamera(const PanelReadout& r, std::vector<Command>& out) {
    if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const glm::vec3 p = r.cameraPosition, t = r.cameraTarget;
    ImGui::Text("position %.3f, %.3f, %.3f", p.x, p.y, p.z);
    ImGui::Text("target   %.3f, %.3f, %.3f", t.x, t.y, t.z);
    // The printed flags carry every digit; the text above only enough to read.
    if (ImGui::Button("print as flags (P)")) out.push_back({Action::PrintCamera});
    ImGui::SameLine();
    if (ImGui::Button("back to the start (Home)")) out.push_back({Action::ResetCamera});
}

void GuiPanel::drawNote(double nowS) const {
    if (nowS > noteUntilS_) return;
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos({size.x * 0.5f, size.y - 20.0f}, ImGuiCond_Always, {0.5f, 1.0f});
    ImGui::SetNextWindowBgAlpha(0.6f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("##note", nullptr, flags)) {
        if (noteIsError_)
            ImGui::TextColored(kErrorColour, "%s", note_.c_str());
        else
            ImGui::TextUnformatted(note_.c_str());
    }
    ImGui::End();
}

// Stays on screen while it holds, unlike a note: what is waiting for the
// person, with the key that deals with it.
void GuiPanel::drawNotice(const PanelReadout& r) {
    if (r.offeredMap.empty() && !r.foreignAutosave) return;
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos({size.x * 0.5f, 10.0f}, ImGuiCond_Always, {0.5f, 0.0f});
    ImGui::SetNextWindowBgAlpha(0.6f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoFocusOnAppearing |
                                   ImGuiWindowFlags_NoSavedSettings;
    if (ImGui::Begin("##notice", nullptr, flags)) {
        if (!r.offeredMap.empty()) ImGui::Text("%s is here from an earlier session: L loads it", r.offeredMap.c_str());
        if (r.foreignAutosave)
            ImGui::TextColored(kErrorColour,
                               "%s was not restored, and blocks autosaving: Ctrl+R recovers it, Ctrl+D "
                               "discards it (Tab: the panel)",
                               r.foreignAutosave->path.c_str());
    }
    ImGui::End();
}

// An ImGui modal, so the rest of the panel waits for the answer; keys answer
// it too (app/key_bindings.h: answerForKey).
void GuiPanel::drawQuestion(std::vector<Command>& out) {
    constexpr const char* kTitle = "Replace a file?";
    if (!asked_ && !ImGui::IsPopupOpen(kTitle)) return;
    if (asked_ && !ImGui::IsPopupOpen(kTitle)) ImGui::OpenPopup(kTitle);
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos({size.x * 0.5f, size.y * 0.5f}, ImGuiCond_Always, {0.5f, 0.5f});
    if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
        return;
    if (!asked_) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    ImGui::Text("%s is there already, and this window did not load or save it.", asked_->c_str());
    if (ImGui::Button("overwrite (O)")) out.push_back({Action::SaveOverwrite});
    ImGui::SameLine();
    ImGui::TextDisabled("the old file is kept as %s", backupPath(*asked_).c_str());
    if (ImGui::Button("save as (A)") && answerPath_[0]) out.push_back({Action::SaveAs, answerPath_.data()});
    ImGui::SameLine();
    ImGui::InputText("##answer", answerPath_.data(), answerPath_.size());
    if (ImGui::Button("cancel (Esc)")) out.push_back({Action::SaveCancel});
    ImGui::EndPopup();
}

void drawHelp() {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos({size.x * 0.5f, size.y * 0.5f}, ImGuiCond_Always, {0.5f, 0.5f});
    // In a small window it fits, and scrolls, rather than run off the edges.
    ImGui::SetNextWindowSizeConstraints({0.0f, 0.0f},
                                        {std::max(size.x - 20.0f, 100.0f), std::max(size.y - 20.0f, 60.0f)});
    ImGui::SetNextWindowBgAlpha(0.85f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("Keys and mouse (F1 hides)", nullptr, flags) &&
        ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        for (const auto& row : kHelp) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row[0]);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(row[1]);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

void drawRecordingBadge(double elapsedS, int dropped) {
    const ImGuiViewport& view = *ImGui::GetMainViewport();
    ImDrawList& draw = *ImGui::GetForegroundDrawList();
    const long whole = long(elapsedS);
    const std::string text = dropped > 0 ? fmt::format("REC {}:{:02d}  {} dropped", whole / 60, whole % 60, dropped)
                                         : fmt::format("REC {}:{:02d}", whole / 60, whole % 60);
    const ImVec2 textSize = ImGui::CalcTextSize(text.c_str());
    const float radius = textSize.y * 0.4f;
    const ImVec2 textAt{view.Pos.x + view.Size.x - textSize.x - 12.0f, view.Pos.y + 10.0f};
    draw.AddCircleFilled({textAt.x - radius - 6.0f, textAt.y + textSize.y * 0.5f}, radius, IM_COL32(230, 30, 30, 255));
    draw.AddText(textAt, IM_COL32(255, 255, 255, 255), text.c_str());
}

} // namespace dimple::app
