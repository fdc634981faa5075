#include "app/window_state.h"

#include "scene/gltf_world.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

namespace dimple::app {

namespace {
// Each +/- press; five presses about triple the radius.
constexpr float kCraterScaleStep = 1.25f;
} // namespace

void WindowApp::apply(const Command& command) {
    switch (command.action) {
    case Action::Quit: window_.requestClose(); break;
    case Action::Screenshot:
    case Action::ScreenshotWithOverlays: screenshotRequested_ = command.action; break;
    case Action::ToggleRecording: toggleRecording(); break;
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
    case Action::ResetCamera: camera_ = FlyCamera(initialCamera(session_.scene)); break;
    case Action::PrintCamera: report(cameraFlags(camera_), false); break;
    case Action::Crater: editor_->pressAtCrosshair(session_.scene, camera_.pose()); break;
    case Action::PullTrigger:
        if (window_.cursorCaptured()) gun_.pull();
        break;
    case Action::ReleaseTrigger: gun_.release(); break;
    case Action::GrowCrater:
    case Action::ShrinkCrater:
        editor_->scaleCrater(command.action == Action::GrowCrater ? kCraterScaleStep : 1.0f / kCraterScaleStep);
        values_.craterSize = editor_->craterSize();
        report(fmt::format("crater radius {:.3f} m, depth {:.3f} m", values_.craterSize.radiusM,
                           values_.craterSize.depthM),
               false);
        break;
    case Action::ExportGltf: exportGltf(); break;
    case Action::Undo: editor_->undo(); break;
    case Action::Redo: editor_->redo(); break;
    case Action::Reset: editor_->reset(); break;
    case Action::Save: saveTo(editor_->savePath(), false); break;
    case Action::SaveAs: saveTo(command.path, false); break;
    case Action::SaveOverwrite:
        if (const auto asked = panel_.asked()) saveTo(*asked, true);
        break;
    case Action::SaveCancel:
        if (const auto asked = panel_.asked()) report("not saved: " + *asked + " is as it was", false);
        answered();
        break;
    case Action::LoadOffered:
        if (offeredMap_.empty())
            report(std::string("L loads a ") + kDefaultSavePath + " found at start; none is offered now", false);
        else
            loadNormalMap(std::string(offeredMap_)); // a copy: loading withdraws the offer
        break;
    case Action::RecoverAutosave:
    case Action::DiscardAutosave: dealWithAutosave(command.action == Action::RecoverAutosave); break;
    case Action::LoadNormalMap: loadNormalMap(command.path); break;
    case Action::LoadScene: loadScene(command.path); break;
    case Action::LoadDropped:
        if (command.path.ends_with(".png"))
            loadNormalMap(command.path);
        else if (command.path.ends_with(".json") || isGltfPath(command.path))
            loadScene(command.path);
        else
            report(command.path + ": drop a .png normal map, a .json scene or a .glb or .gltf model", true);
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
    if (!map->warning.empty()) warn(map->warning);
}

void WindowApp::loadScene(const std::string& path) {
    if (isGltfPath(path)) return loadWorld(path);
    SceneOptions options;
    options.scenePath = path;
    auto loaded = loadSession(options, kWindowMaxTextureSize);
    if (!loaded) return report(loaded.error().message, true);
    if (!keepEdits(path)) return;
    session_ = std::move(loaded).value();
    renderer_.normalMap(0).upload(session_.normalMap);
    resetEditor(session_.normalMapPath);
    values_.reflections = session_.scene.mirrors[0].reflections;
    values_.tint = session_.scene.mirrors[0].tint;
    sceneLoaded(path);
    for (const std::string& warning : sessionWarnings(session_)) warn(warning);
}

// A glTF file becomes the world around the ball as it is: the mirror keeps
// its map, its dents and their history, and only moves to where the rule
// for a file's view (scene/model_view.h) places it.
void WindowApp::loadWorld(const std::string& path) {
    auto world = loadGltfWorld(path);
    if (!world) return report(world.error().message, true);
    MirrorDesc mirror = session_.scene.mirrors[0];
    mirror.center = world->mirrors[0].center;
    mirror.radius = world->mirrors[0].radius;
    session_.scene = std::move(world).value();
    session_.scene.mirrors[0] = mirror;
    sceneLoaded(path);
    for (const std::string& warning : modelWarnings(session_.scene)) warn(warning);
}

// Whatever kind of file the new scene came from, the view starts from its
// camera again.
void WindowApp::sceneLoaded(const std::string& path) {
    camera_ = FlyCamera(initialCamera(session_.scene));
    // Shots resting on the old scene's objects would point at the wrong ones.
    gun_.setSettings(gun_.settings());
    renderer_.invalidateCapture();
    stored_.lastScene = path;
    panel_.setPaths(stored_.lastNormalMap, stored_.lastScene);
    report("loaded the scene " + path, false);
}

// A new map starts a new history: the old steps hold texels of the old map.
void WindowApp::resetEditor(const std::string& mapPath) {
    files_.loaded(mapPath);
    answered(); // a question about saving the old map is moot
    editor_.emplace(renderer_, editSavePath(settings_.saveNormalMapPath, mapPath), values_.craterSize,
                    autosavePlace(mapPath));
    if (!mapPath.empty()) stored_.lastNormalMap = mapPath;
    panel_.setPaths(stored_.lastNormalMap, stored_.lastScene);
    reportRestore();
}

AutosavePlace WindowApp::autosavePlace(const std::string& origin) const {
    std::error_code ec;
    return {autosaveDirectory(), origin, std::filesystem::current_path(ec).string()};
}

void WindowApp::reportRestore() {
    for (const SurfaceEditor::Note& note : editor_->restoreAutosave(kWindowMaxTextureSize))
        report(note.text, note.error);
    updateLoadOffer();
}

// The built-in map, saving to the default file, which an earlier session
// left here: the person may well have meant to go on with it.
void WindowApp::updateLoadOffer() {
    std::error_code ec;
    const bool offered = editor_->origin().empty() && settings_.saveNormalMapPath.empty() &&
                         std::filesystem::exists(kDefaultSavePath, ec);
    if (offered && offeredMap_.empty())
        report(fmt::format("{} is here from an earlier session: L (or the panel's button) loads it; Ctrl+S asks "
                           "before replacing it",
                           kDefaultSavePath),
               false);
    offeredMap_ = offered ? kDefaultSavePath : "";
}

// Ctrl+S, save as and the question's answers all end here: a file this
// session did not load or write is replaced only once the person said so.
void WindowApp::saveTo(const std::string& path, bool replaceAnswered) {
    if (!replaceAnswered && !files_.mayReplace(path)) return askBeforeReplacing(path);
    answered();
    if (auto saved = editor_->saveAs(path, files_); !saved) return panel_.note(saved.error().message, true, simTimeS_);
    panel_.note("saved the normal map to " + path, false, simTimeS_);
    if (const auto& foreign = editor_->foreignAutosave())
        report(foreign->path + " was not restored (" + foreign->why +
                   "); autosaving waits until it is recovered onto this map (Ctrl+R) or discarded (Ctrl+D)",
               true);
    updateLoadOffer();
}

void WindowApp::askBeforeReplacing(const std::string& path) {
    const std::string instead = freeNameBeside(path);
    panel_.ask(path, instead);
    // The question is for the mouse as well as the keys.
    window_.setCursorCaptured(false);
    report(fmt::format("{} is there already, and this window did not load or save it: overwrite it (O; the old file "
                       "is kept as {}), save as {} (A), or cancel (Esc)",
                       path, backupPath(path), instead),
           false);
}

void WindowApp::answered() {
    if (!panel_.asked()) return;
    panel_.closeQuestion();
    window_.setCursorCaptured(!panel_.panelOpen);
}

void WindowApp::dealWithAutosave(bool recover) {
    const auto& foreign = editor_->foreignAutosave();
    if (!foreign) return report("no autosave is waiting to be recovered or discarded", false);
    const std::string path = foreign->path;
    const Status done =
        recover ? editor_->recoverForeignAutosave(kWindowMaxTextureSize) : editor_->discardForeignAutosave();
    if (!done) return report(done.error().message, true);
    report(recover ? "recovered " + path + " onto the map (Ctrl+Z takes it off); unsaved edits are autosaved there"
                   : "discarded " + path + "; unsaved edits are autosaved there again",
           false);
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

void WindowApp::warn(const std::string& text) {
    std::fprintf(stderr, "dimple: warning: %s\n", text.c_str());
    panel_.note("warning: " + text, true, simTimeS_);
}

} // namespace dimple::app
