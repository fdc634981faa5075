#include "app/surface_editor.h"

#include "sim/picking.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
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
    return edit::Press{kMirror, craterAt(*hit, size.radiusM, size.depthM, mirrorMetresPerUnit(mirror))};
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
    return loadedPath.empty() ? kDefaultSavePath : loadedPath;
}

SurfaceEditor::SurfaceEditor(render::Renderer& renderer, std::string savePath, CraterSize size, AutosavePlace place)
    : renderer_(renderer), edits_(renderer), savePath_(std::move(savePath)), size_(size), savedState_(edits_.state(0)),
      base_(edits_.map(0).uploadedName()), place_(std::move(place)),
      autosave_(autosavePathFor(place_.directory, place_.origin, place_.workingDir, savePath_)) {}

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
                                                                   mirrorMetresPerUnit(scene.mirrors[pick->mirror]))});
}

Status SurfaceEditor::saveAs(const std::string& path, SaveGuard& files) {
    auto bytes = encodeNormalMap(path, edits_.map(0).download());
    const Status saved = bytes ? files.write(path, *bytes) : Status(bytes.error());
    if (!saved) {
        std::fprintf(stderr, "dimple: error: %s (the edits are kept)\n", saved.error().message.c_str());
        return saved;
    }
    std::printf("saved the normal map to %s\n", path.c_str());
    // Later Ctrl+S presses go to the new file only once it has been written.
    savePath_ = path;
    savedState_ = edits_.state(0);
    followSaved(path);
    return Ok{};
}

// The saved file is the map's origin now. A later start loads it as the
// file reads, 16-bit rounding and all, so that is the base its autosave names.
void SurfaceEditor::followSaved(const std::string& path) {
    if (auto reread = loadNormalMap(path, std::numeric_limits<int>::max())) base_ = render::normalMapName(*reread);
    place_.origin = path;
    foreign_.reset();
    autosave_.mapSaved(autosavePathFor(place_.directory, path, place_.workingDir, path));
    if (autosave_.blocked()) {
        auto image = loadNormalMap(autosave_.path(), std::numeric_limits<int>::max());
        decline(autosave_.path(), "an autosave this window did not make", image && unfit(*image).empty());
    }
}

Autosave::Download SurfaceEditor::download() const {
    return [this] {
        NormalMapImage image = edits_.map(0).download();
        image.text = {{kBaseKey, base_}};
        return image;
    };
}

// Why the autosave's edits may not go on this map without asking, if so.
std::string SurfaceEditor::unfit(const NormalMapImage& image) const {
    const auto base =
        std::find_if(image.text.begin(), image.text.end(), [](const PngText& t) { return t.key == kBaseKey; });
    if (base == image.text.end()) return "it does not name the map it was made from";
    if (base->text != base_) return "it holds edits of another map";
    return {};
}

void SurfaceEditor::decline(const std::string& path, const std::string& why, bool recoverable) {
    autosave_.block(path + " was not restored (" + why + "); recover it onto this map or discard it to autosave again");
    foreign_ = ForeignAutosave{path, why, recoverable};
}

std::vector<SurfaceEditor::Note> SurfaceEditor::restoreAutosave(int maxTextureSize) {
    std::vector<Note> notes;
    if (auto moved = migrateAutosave(legacyAutosavePath(savePath_), autosave_.path()))
        notes.push_back({std::move(*moved), false});
    const std::string& path = autosave_.path();
    if (std::error_code ec; !std::filesystem::exists(path, ec)) return notes;
    const render::NormalMap& map = edits_.map(0);
    auto image = loadNormalMap(path, maxTextureSize);
    const bool sameSize = image && image->width == map.width() && image->height == map.height();
    std::string why = image ? unfit(*image) : image.error().message;
    if (why.empty() && !sameSize)
        why = fmt::format("it is {}x{}, the map {}x{}", image->width, image->height, map.width(), map.height());
    if (!why.empty()) {
        decline(path, why, sameSize);
        notes.push_back({fmt::format("{}: {}; left as it is, and unsaved edits are not autosaved until it is "
                                     "recovered onto this map (Ctrl+R) or discarded (Ctrl+D): see the panel (Tab)",
                                     path, why),
                         true});
        return notes;
    }
    edits_.apply(edit::Replace{0, std::move(image).value()});
    autosave_.holds(edits_.state(0));
    notes.push_back({fmt::format("restored unsaved edits from {} (Ctrl+Z takes them off, Ctrl+S saves them to {})",
                                 path, savePath_),
                     false});
    return notes;
}

Status SurfaceEditor::recoverForeignAutosave(int maxTextureSize) {
    if (!foreign_) return Error{"no autosave is waiting to be recovered"};
    auto image = loadNormalMap(foreign_->path, maxTextureSize);
    if (!image) return image.error();
    const render::NormalMap& map = edits_.map(0);
    if (image->width != map.width() || image->height != map.height())
        return Error{fmt::format("{}: it is {}x{}, the map {}x{}: load it as a map of its own instead", foreign_->path,
                                 image->width, image->height, map.width(), map.height())};
    edits_.apply(edit::Replace{0, std::move(image).value()});
    // Written again at once, naming this map, so that the next start
    // restores it without asking.
    if (auto kept = autosave_.recovered(edits_.state(0), download()); !kept) return kept;
    foreign_.reset();
    return Ok{};
}

Status SurfaceEditor::discardForeignAutosave() {
    if (!foreign_) return Error{"no autosave is waiting to be discarded"};
    std::error_code ec;
    std::filesystem::remove(foreign_->path, ec);
    if (ec) return Error{fmt::format("{}: cannot delete: {}", foreign_->path, ec.message())};
    autosave_.discarded();
    foreign_.reset();
    return Ok{};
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
