#pragma once
// Mirror meshes for the tests, made by code: a dimple Mesh written as a glTF
// mesh (UVs flipped to glTF's top-left origin, tangents if asked), and the
// shapes the mesh-mirror tests dent and render.

#include "scene/mesh.h"
#include "support/gltf_builder.h"

namespace dimple::test {

struct MeshAttributes {
    bool texcoords = true;
    bool tangents = true;
};

// Returns the glTF mesh's index.
int addMirrorMesh(GltfBuilder& b, const Mesh& mesh, MeshAttributes attributes = {});

// A UV sphere of this radius (scene/mesh.h's layout, segments x rings).
Mesh uvSphere(float radius, int segments, int rings);

// A box of these full extents with its edges rounded to `round`, each of its
// six faces (and their share of the rounding) its own UV island in a 3x2
// atlas: a convex mirror that is not a sphere, with seams.
Mesh roundedBox(glm::vec3 size, float round, int steps);

} // namespace dimple::test
