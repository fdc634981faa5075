#include "app/gun.h"

namespace dimple::app {

Gun::Gun(const ProjectileSettings& settings, const render::Renderer& renderer)
    : projectiles_(settings), renderer_(renderer) {}

Status Gun::fireVolley(glm::vec3 muzzle, std::span<const glm::vec3> targets) {
    return dimple::fireVolley(projectiles_, muzzle, targets, 0.0);
}

Gun::Frame Gun::update(const render::CameraPose& camera, const Scene& scene, double timeS, CraterSize size) {
    for (int shots = trigger_.fires(timeS); shots > 0; --shots)
        projectiles_.fire({camera.position, camera.forward}, timeS);
    impacts_.clear();
    projectiles_.advanceTo(timeS, scene, renderer_.mirrorBodies(scene), impacts_);
    presses_.clear();
    for (const Impact& impact : impacts_)
        presses_.push_back(
            edit::Press{impact.mirror, craterFromImpact(impact, {.radius = size.radiusM, .depth = size.depthM})});
    drawn_.clear();
    drawnIds_.clear();
    projectiles_.appendObjects(scene, timeS, drawn_, &drawnIds_);
    return {drawn_, drawnIds_, presses_};
}

} // namespace dimple::app
