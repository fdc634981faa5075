#include "app/fly_camera.h"

#include <fmt/format.h>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace dimple::app {

namespace {
constexpr float kRadiansPerPixel = 0.0025f;
constexpr float kWalkSpeed = 3.0f; // m/s
constexpr float kFastFactor = 4.0f;
// Short of straight up or down, where yaw would lose its meaning.
constexpr float kMaxPitch = 0.5f * glm::pi<float>() - 0.01f;
} // namespace

FlyCamera::FlyCamera(const render::CameraPose& pose)
    : position_(pose.position), targetDistance_(glm::length(pose.forward)), fovYDeg_(pose.fovYDeg) {
    const glm::vec3 f = glm::normalize(pose.forward);
    pitchRad_ = std::clamp(std::asin(std::clamp(f.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    yawRad_ = std::atan2(f.x, -f.z);
}

void FlyCamera::turn(float dx, float dy) {
    yawRad_ += dx * kRadiansPerPixel;
    pitchRad_ = std::clamp(pitchRad_ - dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void FlyCamera::move(const MoveInput& input, float dtS) {
    const render::CameraPose p = pose();
    const glm::vec3 forward = glm::normalize(p.forward);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const float speed = kWalkSpeed * (input.fast ? kFastFactor : 1.0f) * dtS;
    position_ += speed * (input.axes.x * right + input.axes.y * glm::vec3(0, 1, 0) + input.axes.z * forward);
}

render::CameraPose FlyCamera::pose() const {
    const glm::vec3 forward{std::cos(pitchRad_) * std::sin(yawRad_), std::sin(pitchRad_),
                            -std::cos(pitchRad_) * std::cos(yawRad_)};
    return {position_, forward, fovYDeg_};
}

glm::vec3 FlyCamera::target() const { return position_ + pose().forward * targetDistance_; }

std::string cameraFlags(const FlyCamera& camera) {
    const glm::vec3 p = camera.pose().position, t = camera.target();
    // fmt's "{}" of a float is its shortest round-tripping decimal.
    return fmt::format("--camera-position {},{},{} --camera-target {},{},{}", p.x, p.y, p.z, t.x, t.y, t.z);
}

} // namespace dimple::app
