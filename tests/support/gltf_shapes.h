#pragma once
// Whole glTF shapes for the tests that need a model rather than one
// triangle: a box to look at, and a room to stand in.

#include "support/gltf_builder.h"

#include <glm/glm.hpp>

namespace dimple::test {

// A box of these full extents about the origin as a mesh of 12 triangles,
// counter-clockwise seen from outside; facingIn turns them to face its
// inside, as a room's walls do. Returns the mesh's index.
int addBoxMesh(GltfBuilder& b, glm::vec3 size, bool facingIn = false);

// A perspective camera (yfov in radians) on a new root node with this
// translation and rotation quaternion [x, y, z, w]. Returns the camera's index.
int addCamera(GltfBuilder& b, float yfovRad, glm::vec3 translation, glm::vec4 rotation = {0, 0, 0, 1});

} // namespace dimple::test
