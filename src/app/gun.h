#pragma once
// The left button fires from the camera along the view while the cursor is
// captured, 8 shots a second while held; --shoot-at fires a volley at time 0,
// in the window and in `dimple render` alike. The shots step with the
// frame's time; what lands becomes a Press for the caller to apply, so in
// the window a shot undoes like Space.

#include "app/surface_editor.h"
#include "sim/edit_command.h"
#include "sim/projectiles.h"

#include <span>
#include <vector>

namespace dimple::app {

class Gun {
public:
    // The renderer's mirrors are what the shots can dent; it must outlive the gun.
    Gun(const ProjectileSettings& settings, const render::Renderer& renderer);

    // The left button, as it goes down and up; the next update fires.
    void pull() { trigger_.pull(); }
    void release() { trigger_.release(); }

    // One shot from `muzzle` at time 0 toward each of `targets` (world
    // points); fails, firing nothing, as sim's fireVolley does.
    Status fireVolley(glm::vec3 muzzle, std::span<const glm::vec3> targets);

    struct Frame {
        std::span<const Object> shots;        // in flight or resting, to draw
        std::span<const std::uint64_t> ids;   // one per shot, its own from frame to frame
        std::span<const EditCommand> presses; // the craters of those that landed
    };
    // Shots land with the size Space presses, scaled by their speed (CraterLaw).
    Frame update(const render::CameraPose& camera, const Scene& scene, double timeS, CraterSize size);

    const ProjectileSettings& settings() const { return projectiles_.settings(); }
    // For the panel's sliders. A trajectory is one closed form from its
    // muzzle, so shots in flight cannot take new settings: they are dropped.
    void setSettings(const ProjectileSettings& settings) { projectiles_ = Projectiles(settings); }

private:
    Projectiles projectiles_;
    Trigger trigger_;
    const render::Renderer& renderer_;
    std::vector<Impact> impacts_;
    std::vector<EditCommand> presses_;
    std::vector<Object> drawn_;
    std::vector<std::uint64_t> drawnIds_;
};

} // namespace dimple::app
