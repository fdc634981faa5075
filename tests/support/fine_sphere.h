#pragma once
// A finely tessellated unit sphere (128x64; the renderer's mirror is 96x48)
// and its BVH, built once per test binary: the CPU tests of picking,
// projectiles and crater footprints are about the geometry, so the mesh only
// has to be a close sphere. Each test states its own chordal tolerance.

#include "scene/mesh.h"
#include "sim/mesh_bvh.h"

namespace dimple::test {

inline const Mesh& fineSphere() {
    static const Mesh mesh = makeUvSphere(128, 64);
    return mesh;
}

inline const MeshBvh& fineSphereBvh() {
    static const MeshBvh bvh(fineSphere());
    return bvh;
}

} // namespace dimple::test
