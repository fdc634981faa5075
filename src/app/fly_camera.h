#pragma once
// A first-person camera: mouse turns it, WASD/QE move it.

#include "render/frame.h"

#include <string>

namespace dimple::app {

struct MoveInput {
    glm::vec3 axes{0.0f}; // x right, y up, z forward, each -1..1
    bool fast = false;
};

class FlyCamera {
public:
    // pose.forward points at the target, and is as long as the way to it.
    explicit FlyCamera(const render::CameraPose& pose);

    void turn(float dxPixels, float dyPixels);
    void move(const MoveInput& input, float dtS);
    render::CameraPose pose() const; // forward of unit length
    // Straight ahead, as far away as the target it started with.
    glm::vec3 target() const;

private:
    glm::vec3 position_;
    float targetDistance_;
    float yawRad_;
    float pitchRad_;
    float fovYDeg_;
};

// "--camera-position X,Y,Z --camera-target X,Y,Z", which `dimple` and
// `dimple render` take to show this view again: each number the shortest
// decimal that reads back as the same float.
std::string cameraFlags(const FlyCamera& camera);

} // namespace dimple::app
