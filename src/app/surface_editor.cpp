#include "app/surface_editor.h"

#include "sim/picking.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace dimple::app {

namespace {

constexpr float kMinRadiusM = 0.01f;

// The tEXt keyword an autosave names its map with.
constexpr const char* kBaseKey = "dimple base map";

} // namespace

Result<edit::Press> craterFromCentre(const render::Renderer& renderer, const Scene& scene, glm::vec3 direction,
                                     CraterSize size) {
    // The first mirror's, until --crater can name another (issue 18's @NAME).
    constexpr std::size_t kMirror = 0;
    const MirrorDesc& mirror = scene.mirrors.at(kMirror);
    const auto hit = pickFromCentre(renderer.mirrorBvh(kMirror), direction, mirrorModel(mirror));
    if (!hit)
        return Error{fmt::format("--crater {},{},{}: the ray from the ball's centre never meets its surface",
                                 direction.x, direction.y, direction.z)};
    return edit::Press{kMirror, craterAt(*hit, size.radiusM, size.depthM, mirror.radius)};
}

Status pressCraters(render::SurfaceEdits& edits, const render::Renderer& renderer, const Scene& scene,
                    const std::vector<glm::vec3>& directions, CraterSize size) {
    for (glm::vec3 d : directions) {
        auto press = craterFromCentre(renderer, scene, d, size);
        if (!press) return press.error();
        edits.apply(std::move(press).value());
    }
    return Ok{};
}

std::string editSavePath(const std::string& saveOption, const std::string& loadedPath) {
    if (!saveOption.empty()) return saveOption;
    return loadedPath.empty() ? "normal_map.png" : loadedPath;
}

SurfaceEditor::SurfaceEditor(render::Renderer& renderer, std::string savePath, CraterSize size)
    : renderer_(renderer), edits_(renderer), savePath_(std::move(savePath)), size_(size), savedState_(edits_.state(0)),
      base_(edits_.map(0).uploadedName()), autosave_(app::autosavePath(savePath_)) {}

Status SurfaceEditor::pressCraters(const Scene& scene, const std::vector<glm::vec3>& directions) {
    return app::pressCraters(edits_, renderer_, scene, directions, size_);
}

void SurfaceEditor::reset() {
    for (std::size_t m = 0; m < edits_.mirrorCount(); ++m) edits_.apply(edit::Reset{m});
}

bool SurfaceEditor::pressAtCrosshair(const Scene& scene, const render::CameraPose& camera) {
    // A miss does nothing.
    const auto pick = pickNearestMirror(renderer_.mirrorBodies(scene), {camera.position, camera.forward});
    return pick && edits_.apply(edit::Press{pick->mirror, craterAt(pick->hit, size_.radiusM, size_.depthM,
                                                                   scene.mirrors[pick->mirror].radius)});
}

Status SurfaceEditor::save() {
    auto saved = edits_.save(0, savePath_);
    if (saved) {
        std::printf("saved the normal map to %s\n", savePath_.c_str());
        savedState_ = edits_.state(0);
        autosave_.mapSaved(savePath_);
    } else {
        std::fprintf(stderr, "dimple: error: %s (the edits are kept)\n", saved.error().message.c_str());
    }
    return saved;
}

Status SurfaceEditor::saveAs(const std::string& path) {
    // Later Ctrl+S presses go to the new file only once it has been written.
    std::string previous = std::exchange(savePath_, path);
    Status saved = save();
    if (!saved) savePath_ = std::move(previous);
    return saved;
}

Autosave::Download SurfaceEditor::download() const {
    return [this] {
        NormalMapImage image = edits_.map(0).download();
        image.text = {{kBaseKey, base_}};
        return image;
    };
}

std::optional<SurfaceEditor::Note> SurfaceEditor::restoreAutosave(int maxTextureSize) {
    const std::string& path = autosave_.path();
    if (std::error_code ec; !std::filesystem::exists(path, ec)) return std::nullopt;
    const auto declined = [&](const std::string& why) {
        autosave_.block(path + " was not restored (" + why + "); move it away to autosave again");
        return Note{
            fmt::format("{}: {}; left as it is, and unsaved edits are not autosaved until it is moved away", path, why),
            true};
    };
    auto image = loadNormalMap(path, maxTextureSize);
    if (!image) return declined(image.error().message);
    const auto base =
        std::find_if(image->text.begin(), image->text.end(), [](const PngText& t) { return t.key == kBaseKey; });
    if (base == image->text.end()) return declined("it does not name the map it was made from");
    if (base->text != base_) return declined("it holds edits of another map");
    const render::NormalMap& map = edits_.map(0);
    if (image->width != map.width() || image->height != map.height())
        return declined(
            fmt::format("it is {}x{}, the map {}x{}", image->width, image->height, map.width(), map.height()));
    edits_.apply(edit::Replace{0, std::move(image).value()});
    autosave_.holds(edits_.state(0));
    return Note{
        fmt::format("restored unsaved edits from {} (Ctrl+Z takes them off, Ctrl+S saves them to {})", path, savePath_),
        false};
}

void SurfaceEditor::tickAutosave(AutosaveClock::time_point now) {
    autosave_.tick(now, edits_.state(0), unsaved(), download());
}

Result<bool> SurfaceEditor::keepUnsaved() { return autosave_.settle(edits_.state(0), unsaved(), download()); }

void SurfaceEditor::scaleCrater(float factor) {
    const float radius = std::max(size_.radiusM * factor, kMinRadiusM);
    size_.depthM *= radius / size_.radiusM;
    size_.radiusM = radius;
}

} // namespace dimple::app
