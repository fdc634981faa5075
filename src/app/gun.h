#pragma once
// The left button fires from the camera along the view while the cursor is
// captured, 8 shots a second while held. The shots step with the frame's
// time; what lands dents the mirror through the editor, so it undoes like Space.

#include "app/surface_editor.h"
#include "sim/mesh_bvh.h"
#include "sim/projectiles.h"

#include <span>
#include <vector>

namespace dimple::app {

class Gun {
public:
    // Fires one shot at time 0 toward each of `shootAt` (world points).
    Gun(const ProjectileSettings& settings, const std::vector<glm::vec3>& shootAt, const MeshBvh& mirror,
        const render::CameraPose& start);

    // The left button, as it goes down and up; the next update fires.
    void pull() { trigger_.pull(); }
    void release() { trigger_.release(); }

    // The shots in flight this frame, to draw.
    std::span<const Object> update(const render::CameraPose& camera, const Scene& scene, double timeS,
                                   SurfaceEditor& editor);

    const ProjectileSettings& settings() const { return projectiles_.settings(); }
    // For the panel's sliders. A trajectory is one closed form from its
    // muzzle, so shots in flight cannot take new settings: they are dropped.
    void setSettings(const ProjectileSettings& settings) { projectiles_ = Projectiles(settings); }

private:
    Projectiles projectiles_;
    Trigger trigger_;
    const MeshBvh& bvh_;
    std::vector<Impact> impacts_;
    std::vector<Object> drawn_;
};

} // namespace dimple::app
