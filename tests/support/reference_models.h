#pragma once
// The reference tracer's glTF models: every node instance of every
// Shape::Model object as world triangles, what a hit on one looks like
// (shading normal, base colour, metal, roughness), and the glTF 2.0
// metallic-roughness BRDF that shades it.
//
// Culling follows glTF: a single-sided material is seen only from its front,
// the counter-clockwise side, which a mirroring placement (negative
// determinant) turns to clockwise; a double-sided one shows its back with
// the normal reversed. MASK materials let rays through below the cutoff.
//
// Not modelled: BLEND (such surfaces are opaque here), normal maps (the
// vertex normals are used), and filtering across mip levels (textures are
// sampled at their base level, bilinearly, or nearest where the sampler's
// magnification filter says so).

#include "scene/gltf_asset.h"
#include "scene/scene.h"
#include "support/triangle_bvh.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace dimple::test {

struct ModelHit {
    double t;
    int object; // index into scene.objects
    std::uint32_t triangle;
    double u, v; // barycentric weights of the triangle's second and third corners
    bool front;
};

// The surface at a hit, all in linear light.
struct ModelSurface {
    glm::dvec3 normal; // unit, turned to the side the ray came from where the material is double-sided
    glm::dvec3 baseColor;
    double metallic = 1.0, roughness = 1.0; // roughness is glTF's perceptual one; alpha_GGX = roughness^2
    double occlusion = 1.0;
    glm::dvec3 emissive{0.0};
    bool unlit = false;
};

class ReferenceModels {
public:
    ReferenceModels(const Scene& scene, double timeS);

    // The nearest model triangle the ray sees (culling and MASK applied) before tMax.
    std::optional<ModelHit> nearest(glm::dvec3 origin, glm::dvec3 dir, double tMax) const;
    ModelSurface surface(const ModelHit& hit) const;

private:
    // One primitive of one node instance of one object.
    struct Placement {
        const GltfAsset* asset;
        const GltfPrimitive* primitive;
        const GltfMaterial* material; // glTF's default material where the primitive names none
        glm::dmat3 normalMatrix;
        int object;
    };
    // A triangle's corners as indices into its primitive, ordered so that
    // counter-clockwise in the world is its front.
    struct Corners {
        std::uint32_t placement;
        std::uint32_t index[3];
    };

    std::vector<BvhTriangle> place(const Scene& scene, double timeS);
    // Factor x texture x COLOR_0, linear RGBA.
    glm::dvec4 baseColorAt(const Corners& corners, double u, double v) const;

    std::vector<Placement> placements_;
    std::vector<Corners> corners_;
    TriangleBvh bvh_; // last: built from what place() fills in
};

// The glTF BRDF times pi, in the form of the specification's Appendix B
// sample implementation, as the renderer has it: (1 - F) c_diff / pi +
// F D V, with Schlick's F from f0 = mix(0.04, base, metallic), GGX's D and
// the height-correlated Smith V. Times pi, it is what a light's radiance
// times n.l is multiplied by: a white, fully rough dielectric is then close
// to a white Lambert surface under the scene's lights. All vectors unit.
glm::dvec3 gltfBrdf(const ModelSurface& s, glm::dvec3 n, glm::dvec3 toViewer, glm::dvec3 toLight);

// What a glTF surface gives without any light: the scene's ambient share of
// its diffuse colour, occluded, plus its emission.
glm::dvec3 gltfUnlitTerms(const ModelSurface& s, double ambient);

} // namespace dimple::test
