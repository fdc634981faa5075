#pragma once
// A first-person camera: mouse turns it, WASD/QE move it.

#include "render/frame.h"

namespace dimple::app {

struct MoveInput {
    glm::vec3 axes{0.0f}; // x right, y up, z forward, each -1..1
    bool fast = false;
};

class FlyCamera {
public:
    explicit FlyCamera(const render::CameraPose& pose);

    void turn(float dxPixels, float dyPixels);
    void move(const MoveInput& input, float dtS);
    render::CameraPose pose() const;

private:
    glm::vec3 position_;
    float yawRad_;
    float pitchRad_;
    float fovYDeg_;
};

} // namespace dimple::app
