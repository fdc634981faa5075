#include "app/window_state.h"

#include <fmt/format.h>

#include <cstdio>

namespace dimple::app {

namespace {
// Each +/- press; five presses about triple the radius.
constexpr float kCraterScaleStep = 1.25f;
} // namespace

void WindowApp::apply(const Command& command) {
    switch (command.action) {
    case Action::Quit: window_.requestClose(); break;
    case Action::Screenshot: screenshotRequested_ = true; break;
    case Action::ToggleNormals:
        values_.mirrorView =
            values_.mirrorView == render::MirrorView::Shaded ? render::MirrorView::Normals : render::MirrorView::Shaded;
        break;
    case Action::ToggleReflections:
        values_.reflections =
            values_.reflections == ReflectionMode::Centre ? ReflectionMode::Corrected : ReflectionMode::Centre;
        break;
    case Action::TogglePanel:
        panel_.panelOpen = !panel_.panelOpen;
        // The panel is for the mouse: opening it frees the cursor, closing it recaptures.
        window_.setCursorCaptured(!panel_.panelOpen);
        break;
    case Action::ToggleHelp: panel_.helpOpen = !panel_.helpOpen; break;
    case Action::ToggleCursor: window_.setCursorCaptured(!window_.cursorCaptured()); break;
    case Action::Crater: editor_->pressAtCrosshair(session_.scene, camera_.pose()); break;
    case Action::GrowCrater:
    case Action::ShrinkCrater:
        editor_->scaleCrater(command.action == Action::GrowCrater ? kCraterScaleStep : 1.0f / kCraterScaleStep);
        values_.craterSize = editor_->craterSize();
        report(fmt::format("crater radius {:.3f} m, depth {:.3f} m", values_.craterSize.radiusM,
                           values_.craterSize.depthM),
               false);
        break;
    case Action::Undo: editor_->undo(); break;
    case Action::Redo: editor_->redo(); break;
    case Action::Reset: editor_->reset(); break;
    case Action::Save:
        if (auto saved = editor_->save(); !saved)
            panel_.note(saved.error().message, true, simTimeS_);
        else
            panel_.note("saved the normal map to " + editor_->savePath(), false, simTimeS_);
        break;
    case Action::SaveAs:
        if (auto saved = editor_->saveAs(command.path); !saved)
            panel_.note(saved.error().message, true, simTimeS_);
        else
            panel_.note("saved the normal map to " + command.path, false, simTimeS_);
        break;
    case Action::LoadNormalMap: loadNormalMap(command.path); break;
    case Action::LoadScene: loadScene(command.path); break;
    case Action::LoadDropped:
        if (command.path.ends_with(".png"))
            loadNormalMap(command.path);
        else if (command.path.ends_with(".json"))
            loadScene(command.path);
        else
            report(command.path + ": drop a .png normal map or a .json scene", true);
        break;
    }
}

void WindowApp::loadNormalMap(const std::string& path) {
    auto map = dimple::loadNormalMap(path, kWindowMaxTextureSize);
    if (!map) return report(map.error().message, true);
    if (!keepEdits(path)) return;
    renderer_.normalMap(0).upload(*map);
    resetEditor(path);
    report("loaded the normal map " + path, false);
}

void WindowApp::loadScene(const std::string& path) {
    SceneOptions options;
    options.scenePath = path;
    auto loaded = loadSession(options, kWindowMaxTextureSize);
    if (!loaded) return report(loaded.error().message, true);
    if (!keepEdits(path)) return;
    session_ = std::move(loaded).value();
    renderer_.normalMap(0).upload(session_.normalMap);
    resetEditor(session_.normalMapPath);
    camera_ = FlyCamera(initialCamera(session_.scene));
    values_.reflections = session_.scene.mirrors[0].reflections;
    values_.tint = session_.scene.mirrors[0].tint;
    // Shots resting on the old scene's objects would point at the wrong ones.
    gun_.setSettings(gun_.settings());
    renderer_.invalidateCapture();
    stored_.lastScene = path;
    report("loaded the scene " + path, false);
}

// A new map starts a new history: the old steps hold texels of the old map.
void WindowApp::resetEditor(const std::string& mapPath) {
    editor_.emplace(renderer_, editSavePath(settings_.saveNormalMapPath, mapPath), values_.craterSize);
    if (!mapPath.empty()) stored_.lastNormalMap = mapPath;
    panel_.setPaths(stored_.lastNormalMap, stored_.lastScene);
    if (const auto note = editor_->restoreAutosave(kWindowMaxTextureSize)) report(note->text, note->error);
}

// Before another map replaces this one: its unsaved edits go to its
// autosave, or the new file is not loaded.
bool WindowApp::keepEdits(const std::string& incoming) {
    const auto kept = editor_->keepUnsaved();
    if (!kept) {
        report(fmt::format("{}: not loaded, so that the unsaved edits are not lost: {}; save them first", incoming,
                           kept.error().message),
               true);
        return false;
    }
    if (*kept) report("unsaved edits kept in " + editor_->autosavePath(), false);
    return true;
}

// Closing keeps unsaved edits in the autosave. Where that fails, the first
// close only warns, so the person can save them elsewhere; a second quits.
// A run with --frames has nobody to ask: it quits with status 2.
bool WindowApp::mayClose(int& status) {
    const auto kept = editor_->keepUnsaved();
    if (kept) {
        if (*kept) report("unsaved edits kept in " + editor_->autosavePath() + "; the next start restores them", false);
        return true;
    }
    const bool scripted = settings_.frames > 0;
    if (scripted || closeWarned_) {
        report("unsaved edits dropped: " + kept.error().message, true);
        if (scripted) status = 2;
        return true;
    }
    report("unsaved edits cannot be kept: " + kept.error().message +
               "; save them (Ctrl+S, or save as in the panel), or quit again to drop them",
           true);
    closeWarned_ = true;
    window_.cancelClose();
    return false;
}

void WindowApp::report(const std::string& text, bool error) {
    if (error)
        std::fprintf(stderr, "dimple: error: %s\n", text.c_str());
    else
        std::printf("%s\n", text.c_str());
    panel_.note(text, error, simTimeS_);
}

} // namespace dimple::app
