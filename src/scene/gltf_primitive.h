#pragma once
// The geometry a glTF primitive needs after its accessors are read: strips
// and fans become triangle lists, and a primitive without normals gets the
// flat ones glTF requires.

#include "scene/gltf_asset.h"

#include <cstdint>
#include <vector>

namespace dimple {

// glTF's mode values for the three triangle modes; the others draw points or lines.
enum class GltfMode : int { Triangles = 4, TriangleStrip = 5, TriangleFan = 6 };

// `sequence` is the primitive's vertex order (its indices, or 0..n-1).
// Triangle i of a strip is (v[i], v[i+1+i%2], v[i+2-i%2]) and of a fan
// (v[i+1], v[i+2], v[0]): the spec's orders, which keep every triangle
// counter-clockwise. Left-over vertices that make no whole triangle are dropped.
std::vector<std::uint32_t> triangulate(GltfMode mode, const std::vector<std::uint32_t>& sequence);

// Gives each triangle its own three vertices carrying its face normal (a
// degenerate triangle gets +Z) and drops the tangents, which glTF says to
// ignore when normals are computed.
void giveFlatNormals(GltfPrimitive& primitive);

// Sets boundsMin/boundsMax from the positions.
void computeBounds(GltfPrimitive& primitive);

} // namespace dimple
