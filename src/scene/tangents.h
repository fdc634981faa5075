#pragma once
// Tangent frames for a mesh whose file gives none, by MikkTSpace's
// conventions, because that is what Blender and the glTF samples bake
// normal maps against: a map baked there reads back undistorted here.
//
// The conventions, as this implementation follows them:
// - each triangle's tangent and bitangent are dP/du and dP/dv from its UV
//   derivatives, v up the image (scene/mesh.h's layout); the sign of the UV
//   area is the triangle's handedness;
// - a vertex's tangent is the sum, over the triangles around it that share
//   its position, normal, UV and handedness, of each triangle's tangent
//   projected into the plane of the vertex normal and weighted by the
//   triangle's angle at that corner (projected the same way);
// - the result is made perpendicular to the normal and unit; w holds the
//   handedness (bitangent = w * cross(normal, tangent));
// - a vertex whose triangles disagree on handedness (a mirrored UV island
//   meeting its original) is split in two, one per handedness.
// Triangles with no UV area give no direction; a vertex that gets none
// takes a direction perpendicular to its normal.

#include "scene/mesh.h"

namespace dimple {

// Fills every vertex's tangent, adding vertices where handedness splits one
// and pointing the indices at them. Positions, normals and UVs are unchanged.
void generateTangents(Mesh& mesh);

} // namespace dimple
