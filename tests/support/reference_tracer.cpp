#include "support/reference_tracer.h"
#include "scene/mirror_mesh.h"
#include "support/reference_models.h"
#include "support/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace dimple::test {

namespace {

using glm::dvec3;

// Reflected rays start this far off the ball so an object touching it is not
// missed by a hair; the ball itself is never in a reflected ray's scene.
constexpr double kSurfaceOffset = 1e-6;

double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double linearToSrgb(double c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
dvec3 srgbToLinear(dvec3 c) { return {srgbToLinear(c.x), srgbToLinear(c.y), srgbToLinear(c.z)}; }
dvec3 linearToSrgb(dvec3 c) { return {linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z)}; }

// In float, as the GL converts a fragment to UNORM8: 0.9f * 255 is exactly
// 229.5 in float (so 230) but 229.49999 in double (so 229).
glm::u8vec3 toBytes(dvec3 srgb) { return glm::u8vec3(glm::round(255.0f * glm::clamp(glm::vec3(srgb), 0.0f, 1.0f))); }

struct Ray {
    dvec3 origin;
    dvec3 dir; // unit length
};

struct Hit {
    double t = std::numeric_limits<double>::infinity();
    dvec3 normal{0.0}; // outward, not yet turned towards the ray
};

std::optional<Hit> hitSphere(const Ray& ray, dvec3 center, double radius) {
    // Half-b quadratic; q avoids the cancellation of -b + sqrt(disc) when b is large.
    const dvec3 oc = ray.origin - center;
    const double a = glm::dot(ray.dir, ray.dir);
    const double b = glm::dot(oc, ray.dir);
    const double c = glm::dot(oc, oc) - radius * radius;
    const double disc = b * b - a * c;
    if (disc < 0.0) return std::nullopt;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a;
    double t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    const double t = t0 > 0.0 ? t0 : t1;
    if (!(t > 0.0)) return std::nullopt;
    return Hit{t, (ray.origin + t * ray.dir - center) / radius};
}

std::optional<Hit> hitBox(const Ray& ray, dvec3 center, dvec3 size) {
    const dvec3 lo = center - 0.5 * size, hi = center + 0.5 * size;
    double tNear = -std::numeric_limits<double>::infinity(), tFar = std::numeric_limits<double>::infinity();
    int nearAxis = -1, farAxis = -1;
    for (int i = 0; i < 3; ++i) {
        if (ray.dir[i] == 0.0) {
            // Parallel to this slab: 0 * inf would be NaN, so decide by position.
            if (ray.origin[i] < lo[i] || ray.origin[i] > hi[i]) return std::nullopt;
            continue;
        }
        double t0 = (lo[i] - ray.origin[i]) / ray.dir[i], t1 = (hi[i] - ray.origin[i]) / ray.dir[i];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) tNear = t0, nearAxis = i;
        if (t1 < tFar) tFar = t1, farAxis = i;
    }
    if (tNear > tFar || !(tFar > 0.0)) return std::nullopt;
    Hit hit;
    if (tNear > 0.0) { // entering through the face on nearAxis
        hit.t = tNear;
        hit.normal[nearAxis] = ray.dir[nearAxis] > 0.0 ? -1.0 : 1.0;
    } else { // starting inside: the face on the way out
        hit.t = tFar;
        hit.normal[farAxis] = ray.dir[farAxis] > 0.0 ? 1.0 : -1.0;
    }
    return hit;
}

std::optional<Hit> hitPlane(const Ray& ray, dvec3 center, dvec3 size) {
    if (ray.dir.y == 0.0) return std::nullopt;
    const double t = (center.y - ray.origin.y) / ray.dir.y;
    if (!(t > 0.0)) return std::nullopt;
    const dvec3 p = ray.origin + t * ray.dir;
    if (std::abs(p.x - center.x) > 0.5 * size.x || std::abs(p.z - center.z) > 0.5 * size.z) return std::nullopt;
    return Hit{t, {0.0, 1.0, 0.0}};
}

// An object where it is at the frame's time.
struct Placed {
    const Object* object;
    dvec3 center;
};

struct SceneHit {
    Hit hit;
    int id = -1;
    std::optional<ModelHit> model; // a glTF model's triangle; hit.normal is then unused
};

// The built-in shapes; glTF models are ReferenceModels' to hit.
std::optional<SceneHit> nearestShape(const std::vector<Placed>& placed, const Ray& ray) {
    std::optional<SceneHit> best;
    for (int i = 0; i < static_cast<int>(placed.size()); ++i) {
        const Object& o = *placed[i].object;
        std::optional<Hit> hit;
        switch (o.shape) {
        case Shape::Plane: hit = hitPlane(ray, placed[i].center, dvec3(o.size)); break;
        case Shape::Box: hit = hitBox(ray, placed[i].center, dvec3(o.size)); break;
        case Shape::Sphere: hit = hitSphere(ray, placed[i].center, o.radius); break;
        case Shape::Model: break;
        }
        if (hit && (!best || hit->t < best->hit.t)) best = SceneHit{*hit, i, std::nullopt};
    }
    return best;
}

dvec3 albedoAt(const Placed& placed, dvec3 point) {
    const Object& o = *placed.object;
    if (o.shape != Shape::Plane || !o.checker || !(o.checker->size > 0.0f)) return dvec3(o.color);
    const double s = o.checker->size;
    const double parity = std::floor((point.x - placed.center.x) / s) + std::floor((point.z - placed.center.z) / s);
    // fmod of a negative odd number is -1: compare magnitudes.
    return std::abs(std::fmod(parity, 2.0)) == 0.0 ? dvec3(o.color) : dvec3(o.checker->color);
}

// What a ray sees, before it becomes a pixel.
struct Seen {
    dvec3 color{0.0};
    bool linear = false; // lit objects are shaded in linear; unlit objects and the sky stay sRGB
    int id = -1;
};

// What one light brings to a point: KHR_lights_punctual's inverse square,
// range window and smooth cone, from the formulas rather than from the
// renderer's shader. Zero for a degenerate light and at a light's own position.
struct Arriving {
    dvec3 toLight{0.0}; // unit
    dvec3 radiance{0.0};
};

Arriving arriving(const Light& light, dvec3 point) {
    const dvec3 linear = srgbToLinear(dvec3(light.color)) * double(light.intensity);
    const dvec3 axis(light.direction);
    if (light.type == LightType::Directional)
        return glm::length(axis) > 0.0 ? Arriving{-glm::normalize(axis), linear} : Arriving{};
    const dvec3 offset = dvec3(light.position) - point;
    const double d = glm::length(offset);
    if (!(d > 0.0)) return {};
    const dvec3 toLight = offset / d;
    double falloff = 1.0 / (d * d);
    if (light.range > 0.0f) falloff *= std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
    if (light.type == LightType::Spot) {
        if (!(glm::length(axis) > 0.0)) return {};
        const double cosOuter = std::cos(glm::radians(double(light.outerConeDeg)));
        const double cosInner = std::cos(glm::radians(double(light.innerConeDeg)));
        const double cosAxis = glm::dot(-glm::normalize(axis), toLight);
        const double cone = std::clamp((cosAxis - cosOuter) / std::max(0.001, cosInner - cosOuter), 0.0, 1.0);
        falloff *= cone * cone;
    }
    return {toLight, linear * falloff};
}

struct Tracer {
    const Scene& scene;
    std::vector<Placed> placed;
    ReferenceModels models;

    Tracer(const Scene& s, double timeS) : scene(s), models(s, timeS) {
        for (const Object& o : s.objects) placed.push_back({&o, dvec3(objectCenterAt(o, timeS))});
    }

    // Lambert under every light of the scene, plus ambient; n faces the viewer.
    dvec3 lightAt(dvec3 point, dvec3 n) const {
        dvec3 sum(static_cast<double>(scene.ambient));
        for (const Light& light : scene.lights) {
            const Arriving a = arriving(light, point);
            sum += a.radiance * std::max(0.0, glm::dot(n, a.toLight));
        }
        return sum;
    }

    dvec3 sky(dvec3 dir) const { return glm::mix(dvec3(scene.sky.bottom), dvec3(scene.sky.top), (dir.y + 1.0) * 0.5); }

    std::optional<SceneHit> nearest(const Ray& ray) const {
        std::optional<SceneHit> best = nearestShape(placed, ray);
        const double tMax = best ? best->hit.t : std::numeric_limits<double>::infinity();
        if (const std::optional<ModelHit> model = models.nearest(ray.origin, ray.dir, tMax))
            best = SceneHit{Hit{model->t, dvec3(0.0)}, model->object, model};
        return best;
    }

    // Objects and sky only: the ball is convex, so it never sees itself.
    Seen traceObjects(const Ray& ray) const { return shade(ray, nearest(ray)); }

    Seen shade(const Ray& ray, const std::optional<SceneHit>& hit) const {
        if (!hit) return {sky(ray.dir), false, -1};
        if (hit->model) return shadeModel(*hit, ray);
        const Placed& p = placed[hit->id];
        const dvec3 point = ray.origin + hit->hit.t * ray.dir;
        const dvec3 albedo = albedoAt(p, point);
        if (p.object->unlit) return {albedo, false, hit->id};
        // Two-sided: light the face the ray sees.
        const dvec3 n = glm::dot(hit->hit.normal, ray.dir) > 0.0 ? -hit->hit.normal : hit->hit.normal;
        return {srgbToLinear(albedo) * lightAt(point, n), true, hit->id};
    }

    // Linear, as the renderer's glTF materials: KHR_materials_unlit is the base colour itself.
    Seen shadeModel(const SceneHit& hit, const Ray& ray) const {
        const ModelSurface s = models.surface(*hit.model);
        if (s.unlit) return {s.baseColor, true, hit.id};
        const dvec3 point = ray.origin + hit.hit.t * ray.dir;
        dvec3 lin = gltfUnlitTerms(s, scene.ambient);
        for (const Light& light : scene.lights) {
            const Arriving a = arriving(light, point);
            lin +=
                a.radiance * std::max(0.0, glm::dot(s.normal, a.toLight)) * gltfBrdf(s, s.normal, -ray.dir, a.toLight);
        }
        return {lin, true, hit.id};
    }

    glm::u8vec3 mirrorPixel(const Ray& ray, const Hit& ballHit, int& id) const {
        dvec3 n = ballHit.normal;
        if (glm::dot(n, ray.dir) > 0.0) n = -n; // camera inside the ball
        const dvec3 point = ray.origin + ballHit.t * ray.dir;
        const Ray reflected{point + kSurfaceOffset * n, ray.dir - 2.0 * glm::dot(ray.dir, n) * n};
        const Seen seen = traceObjects(reflected);
        id = seen.id;
        const double reflectance = scene.mirrors[0].reflectance;
        // A full mirror passes sRGB through untouched: a round trip through
        // linear could tip a colour sitting on .5 of a byte the other way.
        if (!seen.linear && reflectance == 1.0) return toBytes(seen.color);
        const dvec3 lin = seen.linear ? seen.color : srgbToLinear(seen.color);
        return toBytes(linearToSrgb(glm::clamp(lin * reflectance, 0.0, 1.0)));
    }
};

// A mesh mirror as the renderer draws it: its triangles where the mirror
// pass puts them (mirrorModel), the normal interpolated across each, in
// double precision on the tracer's own tree. Back faces are passed through,
// as the pass culls them.
class MirrorMeshTracer {
public:
    explicit MirrorMeshTracer(const MirrorDesc& mirror) : mesh_(&mirror.mesh->mesh), model_(mirrorModel(mirror)) {
        std::vector<BvhTriangle> triangles;
        for (std::size_t t = 0; t < triangleCount(*mesh_); ++t) {
            const Triangle tri = triangle(*mesh_, t);
            triangles.push_back({place(tri.a), place(tri.b), place(tri.c)});
        }
        bvh_.emplace(std::move(triangles));
    }

    std::optional<Hit> hit(const Ray& ray) const {
        const auto h = bvh_->nearest(ray.origin, ray.dir, std::numeric_limits<double>::infinity(),
                                     [](const TriangleHit& hit) { return hit.front; });
        if (!h) return std::nullopt;
        const std::uint32_t* idx = &mesh_->indices[3 * std::size_t(h->triangle)];
        const dvec3 n = (1.0 - h->u - h->v) * dvec3(mesh_->vertices[idx[0]].normal) +
                        h->u * dvec3(mesh_->vertices[idx[1]].normal) + h->v * dvec3(mesh_->vertices[idx[2]].normal);
        return Hit{h->t, glm::normalize(glm::dmat3(glm::mat3(model_)) * n)};
    }

private:
    dvec3 place(glm::vec3 p) const { return dvec3(model_ * glm::vec4(p, 1.0f)); }

    const Mesh* mesh_;
    glm::mat4 model_;
    std::optional<TriangleBvh> bvh_;
};

// The camera as glm::lookAt and glm::perspective build it.
struct CameraRays {
    dvec3 origin, forward, right, up;
    double tanHalfY, aspect;
    int width, height;

    CameraRays(const Camera& camera, int w, int h) : width(w), height(h) {
        origin = dvec3(camera.position);
        const dvec3 view = dvec3(camera.target) - origin;
        forward = glm::length(view) > 0.0 ? glm::normalize(view) : dvec3(0.0, 0.0, -1.0);
        // Looking (nearly) straight up or down, +Y cannot be up; the screen's top is then towards -Z / +Z.
        dvec3 worldUp(0.0, 1.0, 0.0);
        if (std::abs(forward.y) > 0.999) worldUp = forward.y < 0.0 ? dvec3(0.0, 0.0, -1.0) : dvec3(0.0, 0.0, 1.0);
        right = glm::normalize(glm::cross(forward, worldUp));
        up = glm::cross(right, forward);
        tanHalfY = std::tan(glm::radians(static_cast<double>(camera.fovYDeg)) * 0.5);
        aspect = static_cast<double>(w) / h;
    }

    // Through the centre of pixel (x, y), y = 0 the top row.
    Ray through(int x, int y) const {
        const double ndcX = 2.0 * (x + 0.5) / width - 1.0;
        const double ndcY = 1.0 - 2.0 * (y + 0.5) / height;
        const dvec3 dir = forward + right * (ndcX * tanHalfY * aspect) + up * (ndcY * tanHalfY);
        return {origin, glm::normalize(dir)};
    }
};

} // namespace

glm::vec3 srgbToLinear(glm::vec3 c) { return glm::vec3(srgbToLinear(dvec3(c))); }
glm::vec3 linearToSrgb(glm::vec3 c) { return glm::vec3(linearToSrgb(dvec3(c))); }

ReferenceFrame traceReference(const Scene& scene, int width, int height, double timeS, bool includeBall) {
    ReferenceFrame frame;
    width = std::max(width, 0), height = std::max(height, 0);
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    frame.image.width = width, frame.image.height = height;
    frame.image.rgb.assign(pixels * 3, 0);
    frame.ballMask.assign(pixels, 0);
    frame.objectId.assign(pixels, -1);
    if (pixels == 0) return frame;

    const Tracer tracer(scene, timeS);
    const CameraRays camera(scene.camera, width, height);
    const bool ballPresent = includeBall && scene.mirrors[0].radius > 0.0f;
    std::optional<MirrorMeshTracer> meshMirror;
    if (ballPresent && scene.mirrors[0].mesh) meshMirror.emplace(scene.mirrors[0]);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * width + x;
            const Ray ray = camera.through(x, y);
            std::optional<Hit> ball;
            if (meshMirror)
                ball = meshMirror->hit(ray);
            else if (ballPresent)
                ball = hitSphere(ray, dvec3(scene.mirrors[0].center), scene.mirrors[0].radius);
            const std::optional<SceneHit> object = tracer.nearest(ray);
            glm::u8vec3 rgb;
            int id = -1;
            if (ball && (!object || ball->t <= object->hit.t)) {
                rgb = tracer.mirrorPixel(ray, *ball, id);
                frame.ballMask[i] = 1;
            } else {
                const Seen seen = tracer.shade(ray, object);
                rgb = toBytes(seen.linear ? linearToSrgb(glm::clamp(seen.color, 0.0, 1.0)) : seen.color);
                id = seen.id;
            }
            frame.objectId[i] = id;
            for (int c = 0; c < 3; ++c) frame.image.rgb[3 * i + c] = rgb[c];
        }
    }
    return frame;
}

} // namespace dimple::test
