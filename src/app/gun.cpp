#include "app/gun.h"

namespace dimple::app {

Gun::Gun(const ProjectileSettings& settings, const std::vector<glm::vec3>& shootAt, const MeshBvh& mirror,
         const render::CameraPose& start)
    : projectiles_(settings), bvh_(mirror) {
    fireVolley(projectiles_, start.position, shootAt, 0.0);
}

std::span<const Object> Gun::update(const render::CameraPose& camera, const Scene& scene, double timeS,
                                    SurfaceEditor& editor) {
    for (int shots = trigger_.fires(timeS); shots > 0; --shots)
        projectiles_.fire({camera.position, camera.forward}, timeS);
    impacts_.clear();
    projectiles_.advanceTo(timeS, scene, {bvh_, render::Renderer::mirrorParams(scene).model}, impacts_);
    // Shots dent with the size Space presses.
    const CraterSize size = editor.craterSize();
    for (const Impact& impact : impacts_)
        editor.apply(edit::Press{0, craterFromImpact(impact, {.radius = size.radiusM, .depth = size.depthM})});
    drawn_.clear();
    projectiles_.appendObjects(scene, timeS, drawn_);
    return drawn_;
}

} // namespace dimple::app
