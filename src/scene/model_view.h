#pragma once
// How a glTF file opened as the whole world is first seen: the camera (the
// file's own, or one framed on the model) and where the ball goes in that
// view. The rule, which README.md states for users:
//   - Framed: the camera looks at the model's bounds centre from the front
//     (+Z, glTF's "front") and a little above, far enough that the bounds'
//     sphere fills half the frame's height.
//   - The ball sits on the line of sight through a point low and to the
//     right of the frame's centre (kBallAim), at half the distance to the
//     first triangle that line meets or, when it meets none, as far as the
//     model's bounds centre. Its radius is kBallShare of the half-frame at
//     that distance, at most kBallClearance of the distance from its
//     centre to the nearest triangle, and no more than fits in a square
//     frame (which binds only at fields of view over about 80 degrees).
// Half-way to the first surface keeps the ball in the free space the camera
// is in (a room's inside, or the air before a box), and the clearance keeps
// it out of every triangle, so neither holds the other; off the centre line
// it leaves what the camera looks at in sight.

#include "scene/gltf_asset.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

namespace dimple {

// Where the ball's centre is aimed, in half-frame heights from the centre
// (right, up). Within a frame at least as wide as it is high, the ball
// stays inside it.
inline constexpr glm::vec2 kBallAim{0.6f, -0.3f};
inline constexpr float kBallShare = 0.3f;
inline constexpr float kBallClearance = 0.8f;
// The framed model's bounding sphere, in half-frame heights.
inline constexpr float kModelShare = 0.5f;

// The camera a glTF camera gives: its place and its view down local -Z,
// with +Y up (a rolled camera loses its roll), the target 1 m along the view.
Camera cameraFrom(const GltfCamera& camera);

// The demo's field of view, looking at the asset's bounds as described above.
Camera framedCamera(const GltfAsset& asset);

// The ball in `camera`'s view of the asset, by the rule above; the rest of
// MirrorDesc keeps its defaults.
MirrorDesc placeBall(const GltfAsset& asset, const Camera& camera);

} // namespace dimple
