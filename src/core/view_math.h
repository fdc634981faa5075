#pragma once
// Camera and cube-face matrices. One definition, shared by the renderer, the
// picker and the tests, so the conventions cannot drift apart.

#include <glm/glm.hpp>

#include <array>

namespace dimple {

// +Y, unless the view is (nearly) vertical: then the up vector that keeps
// screen-up pointing away from the viewer's feet (-Z looking down, +Z up).
glm::vec3 upFor(glm::vec3 forward);

glm::mat4 lookAlong(glm::vec3 eye, glm::vec3 forward);

// Infinite far plane: scenes have no natural far distance, and depth
// precision at the near plane is what matters.
glm::mat4 perspectiveInfinite(float fovYRad, float aspect, float zNear);

// OpenGL's cube-map layout (GL 4.5 §8.13, Table 8.19): for face +X the
// texture's s axis runs along -Z and t along -Y. A camera that renders a face
// must map window x to s and window y to t, which is what these up vectors do
// with a standard right-handed lookAt. Getting one wrong mirrors that face.
struct CubeFace {
    glm::vec3 forward;
    glm::vec3 up;
};
const std::array<CubeFace, 6>& cubeFaces(); // in GL order: +X -X +Y -Y +Z -Z

glm::mat4 cubeFaceView(glm::vec3 center, int face);
glm::mat4 cubeFaceProjection(float zNear); // 90 degrees, aspect 1

// Which face a direction falls on, and its (s, t) in [0,1] on that face,
// exactly as the GL samples a cube map.
struct CubeTexel {
    int face;
    glm::vec2 st;
};
CubeTexel cubeLookup(glm::vec3 direction);

struct Sphere {
    glm::vec3 center;
    float radius;
};

// Six planes of a view-projection's frustum (infinite far plane: its far
// plane is degenerate and always passes). Normals point inwards.
struct Frustum {
    std::array<glm::vec4, 6> planes;
};
Frustum frustumOf(const glm::mat4& viewProj);
bool intersects(const Frustum& frustum, const Sphere& sphere);

// A unit vector at right angles to the unit vector n, any one.
glm::vec3 anyPerpendicular(glm::vec3 n);

// Pixels, lower-left origin as the GL counts them.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
    long long pixels() const { return static_cast<long long>(width) * height; }
    bool operator==(const PixelRect&) const = default;
};

// Every pixel whose centre sees the sphere, and a pixel more for the GPU's
// rounding, clipped to the viewport. The whole viewport when the sphere
// reaches behind the eye, where projecting it says nothing useful.
PixelRect pixelBounds(const glm::mat4& viewProj, const Sphere& sphere, glm::ivec2 viewport);
// The smallest rectangle holding both; an empty one holds nothing.
PixelRect unite(const PixelRect& a, const PixelRect& b);

} // namespace dimple
