#pragma once
// How much of a mesh's UV layout is used twice. A crater is stamped into the
// texels under it, so where two parts of the surface share texels (mirrored
// or stacked islands, common in game assets) one dent shows in both places.

#include "scene/mesh.h"

namespace dimple {

// The fraction of the covered UV area (in [0,1]^2, wrapped) that more than
// one triangle covers, measured on a grid of `resolution` cells a side:
// fine enough that a shared edge, which covers no cell twice under the fill
// rule, is told apart from real overlap. 0 for a mesh that covers nothing.
float uvOverlapFraction(const Mesh& mesh, int resolution = 512);

} // namespace dimple
