#include "support/accuracy_scenes.h"
#include "support/gltf_models.h"
#include "support/scene_builders.h"

#include <cmath>

namespace dimple::test {

namespace {

// Far apart in RGB, so a pixel snaps to the right one even after bilinear
// blending with a neighbour has moved it a little.
constexpr glm::vec3 kSky{0.55f, 0.7f, 0.95f};
constexpr glm::vec3 kRed{0.9f, 0.15f, 0.15f};
constexpr glm::vec3 kGreen{0.15f, 0.75f, 0.2f};
constexpr glm::vec3 kBlue{0.15f, 0.25f, 0.85f};
constexpr glm::vec3 kYellow{0.95f, 0.85f, 0.1f};
constexpr glm::vec3 kMagenta{0.8f, 0.2f, 0.8f};
constexpr glm::vec3 kCyan{0.1f, 0.8f, 0.8f};
constexpr glm::vec3 kOrange{0.95f, 0.5f, 0.05f};
constexpr glm::vec3 kWhite{0.92f, 0.92f, 0.9f};
constexpr glm::vec3 kDark{0.2f, 0.2f, 0.25f};

// A checkered floor: its cells show where the mirror puts each point of it.
// It ends 8 m out: farther, a cell shrinks below two of the cube's texels
// seen from the ball, the capture's own point sampling aliases it, and no
// lookup could match the tracer there.
Object checkerFloor(float y, float cell = 1.0f) {
    Object o;
    o.shape = Shape::Plane;
    o.center = {0.0f, y, 0.0f};
    o.size = {16.0f, 1.0f, 16.0f};
    o.color = kWhite;
    o.checker = Checker{kDark, cell};
    o.unlit = true;
    return o;
}

Scene baseScene(Camera camera) {
    Scene scene;
    scene.camera = camera;
    scene.sky = {kSky, kSky};
    scene.mirrors[0] = MirrorDesc{};
    scene.mirrors[0].reflectance = 1.0f;
    scene.objects.clear();
    return scene;
}

AccuracyScene nearBoxes() {
    Scene s = baseScene({{0.0f, 1.4f, 4.0f}, {0.0f, 1.0f, 0.0f}, 55.0f});
    s.objects = {checkerFloor(0.0f), unlitBox({2.0f, 1.0f, 0.3f}, {0.8f, 1.6f, 0.8f}, kRed),
                 unlitBox({-1.9f, 0.6f, 1.0f}, {0.8f, 0.8f, 0.8f}, kBlue),
                 unlitBox({1.2f, 0.4f, 1.8f}, {0.7f, 0.8f, 0.7f}, kYellow),
                 unlitBox({0.0f, 1.0f, -2.2f}, {1.5f, 1.5f, 0.5f}, kMagenta)};
    return {"near_boxes", s};
}

AccuracyScene spheresAround() {
    Scene s = baseScene({{0.0f, 1.8f, 4.2f}, {0.0f, 1.0f, 0.0f}, 50.0f});
    s.objects = {checkerFloor(0.0f)};
    const glm::vec3 colors[] = {kRed, kGreen, kBlue, kYellow, kMagenta, kCyan};
    for (int i = 0; i < 6; ++i) {
        // None on the camera's side, where it would hide the ball.
        const float a = glm::radians(45.0f + 54.0f * float(i));
        s.objects.push_back(unlitSphere({1.8f * std::sin(a), 1.0f, 1.8f * std::cos(a)}, 0.45f, colors[i]));
    }
    return {"spheres_around", s};
}

AccuracyScene aboveBelow() {
    Scene s = baseScene({{0.3f, 1.9f, 4.0f}, {0.0f, 2.0f, 0.0f}, 55.0f});
    s.mirrors[0].center = {0.0f, 2.0f, 0.0f};
    s.objects = {checkerFloor(0.0f), unlitBox({0.0f, 3.6f, 0.0f}, {2.6f, 0.3f, 2.6f}, kCyan),
                 unlitBox({0.0f, 0.5f, 0.0f}, {0.8f, 1.0f, 0.8f}, kOrange),
                 unlitBox({1.5f, 3.0f, 1.2f}, {0.6f, 0.6f, 0.6f}, kGreen)};
    return {"above_below", s};
}

AccuracyScene room() {
    Scene s = baseScene({{0.6f, 1.7f, 2.6f}, {0.0f, 1.2f, 0.0f}, 65.0f});
    s.mirrors[0].center = {0.0f, 1.2f, 0.0f};
    const float half = 3.0f, height = 3.5f, wall = 0.2f;
    s.objects = {checkerFloor(0.0f),
                 unlitBox({half, 0.5f * height, 0.0f}, {wall, height, 2.0f * half}, kRed),
                 unlitBox({-half, 0.5f * height, 0.0f}, {wall, height, 2.0f * half}, kGreen),
                 unlitBox({0.0f, 0.5f * height, -half}, {2.0f * half, height, wall}, kBlue),
                 unlitBox({0.0f, 0.5f * height, half}, {2.0f * half, height, wall}, kYellow),
                 unlitBox({0.0f, height, 0.0f}, {2.0f * half, wall, 2.0f * half}, kWhite),
                 unlitBox({-1.5f, 0.5f, 0.9f}, {0.7f, 1.0f, 0.7f}, kMagenta)};
    return {"room", s};
}

// The camera close enough that much of the ball is seen at grazing angles,
// where the reflected rays leave the surface almost tangentially.
AccuracyScene grazingClose() {
    Scene s = baseScene({{0.0f, 1.1f, 2.2f}, {0.0f, 1.0f, 0.0f}, 70.0f});
    s.objects = {checkerFloor(0.0f), unlitBox({1.7f, 1.0f, -0.4f}, {0.6f, 1.2f, 0.6f}, kRed),
                 unlitBox({-1.6f, 1.2f, -0.2f}, {0.6f, 0.6f, 0.6f}, kBlue),
                 unlitBox({0.0f, 2.6f, 0.3f}, {0.8f, 0.4f, 0.8f}, kGreen),
                 unlitSphere({0.0f, 1.0f, -1.9f}, 0.6f, kOrange)};
    return {"grazing_close", s};
}

// Low over the floor, so the floor's reflection is seen at grazing angles.
AccuracyScene grazingLow() {
    Scene s = baseScene({{2.2f, 0.3f, 2.6f}, {0.0f, 0.8f, 0.0f}, 50.0f});
    s.objects = {checkerFloor(0.0f, 0.5f), unlitBox({-1.2f, 0.4f, 1.6f}, {0.8f, 0.8f, 0.8f}, kMagenta),
                 unlitBox({1.6f, 0.3f, -0.6f}, {0.6f, 0.6f, 0.6f}, kCyan),
                 unlitSphere({-0.6f, 0.35f, -1.5f}, 0.35f, kYellow)};
    return {"grazing_low", s};
}

// Control: everything far away, where the centre approximation is nearly
// right too, and the corrected lookup must be about as good.
AccuracyScene farObjects() {
    Scene s = baseScene({{0.0f, 1.4f, 4.0f}, {0.0f, 1.0f, 0.0f}, 55.0f});
    s.objects = {unlitBox({30.0f, 5.0f, 0.0f}, {8.0f, 10.0f, 8.0f}, kRed),
                 unlitBox({-25.0f, 3.0f, 20.0f}, {10.0f, 6.0f, 6.0f}, kBlue),
                 unlitBox({0.0f, 4.0f, 40.0f}, {16.0f, 8.0f, 4.0f}, kGreen),
                 unlitSphere({10.0f, 25.0f, 20.0f}, 6.0f, kYellow)};
    return {"far_objects", s, false};
}

// Towers of unlit glTF cubes: one mesh drawn by several nodes (TRS, a
// matrix, a mirroring scale), the file placed twice, turned and scaled.
std::shared_ptr<const GltfAsset> towersFile() {
    GltfBuilder b;
    const int red = addMesh(b, makeBox(), addUnlitMaterial(b, kRed));
    const int yellow = addMesh(b, makeBox(), addUnlitMaterial(b, kYellow));
    const int blue = addMesh(b, makeBox(), addUnlitMaterial(b, kBlue));
    b.addRootNode({{"mesh", red}, {"translation", {0.0, 0.7, 0.0}}, {"scale", {0.6, 1.4, 0.6}}});
    // 45 degrees about Y, half size, on top: as a column-major matrix.
    const double c = 0.5 * std::sqrt(0.5);
    b.addRootNode({{"mesh", yellow}, {"matrix", {c, 0, -c, 0, 0, 0.5, 0, 0, c, 0, c, 0, 0, 1.65, 0, 1}}});
    b.addRootNode({{"mesh", red}, {"translation", {0.75, 0.2, 0.35}}, {"scale", {0.4, 0.4, 0.4}}});
    b.addRootNode({{"mesh", blue}, {"translation", {-0.2, 0.25, 0.65}}, {"scale", {-0.5, 0.5, 0.5}}});
    return loadBuilt(b, "towers.glb");
}

// 8192 triangles: where the capture's texels and the tracer's facets must agree.
std::shared_ptr<const GltfAsset> globeFile() {
    GltfBuilder b;
    b.addRootNode({{"mesh", addMesh(b, makeUvSphere(64, 64), addUnlitMaterial(b, kCyan))}});
    return loadBuilt(b, "globe.glb");
}

// A wall facing +Z, put behind the camera: the ball sees its back, which
// only a double-sided material shows.
std::shared_ptr<const GltfAsset> wallFile() {
    GltfBuilder b;
    const int mesh = addMesh(b, makePlane(), addUnlitMaterial(b, kMagenta));
    b.json["materials"][0]["doubleSided"] = true;
    b.addRootNode({{"mesh", mesh}, {"rotation", {std::sqrt(0.5), 0, 0, std::sqrt(0.5)}}}); // XZ to XY, facing +Z
    return loadBuilt(b, "wall.glb");
}

AccuracyScene gltfModels() {
    Scene s = baseScene({{0.0f, 1.4f, 4.0f}, {0.0f, 1.0f, 0.0f}, 55.0f});
    s.models = {{"towers.glb", towersFile()}, {"globe.glb", globeFile()}, {"wall.glb", wallFile()}};
    s.objects = {checkerFloor(0.0f), modelObject(0, {1.9f, 0.0f, 0.1f}, {0.0f, 30.0f, 0.0f}),
                 modelObject(0, {-1.9f, 0.0f, 0.7f}, {0.0f, -40.0f, 0.0f}, glm::vec3(0.8f)),
                 modelObject(1, {1.2f, 0.45f, 1.8f}, {}, glm::vec3(0.45f)),
                 modelObject(2, {0.3f, 1.5f, 5.2f}, {}, {6.0f, 3.0f, 1.0f})};
    return {"gltf_models", s};
}

} // namespace

std::vector<AccuracyScene> accuracyScenes() {
    return {nearBoxes(),    spheresAround(), aboveBelow(), room(),
            grazingClose(), grazingLow(),    farObjects(), gltfModels()};
}

} // namespace dimple::test
