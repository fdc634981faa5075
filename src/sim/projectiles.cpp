#include "sim/projectiles.h"

#include "core/view_math.h"
#include "sim/collide.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace dimple {

namespace {

// Time in steps. A time within a millionth of a step of a boundary is on it:
// 0.1 s is 24 steps although 0.1 / (1 / 240.0) is 24.000000000000004.
double stepsIn(double timeS) {
    const double s = timeS / kProjectileStepS, whole = std::round(s);
    return std::abs(s - whole) < 1e-6 ? whole : s;
}

bool isFinite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

// What a step tests against: the mirrors, fixed for one advanceTo, and the
// scene's objects where they are at the end of the step.
struct Projectiles::Obstacles {
    struct Mirror {
        const MeshBvh& bvh;
        glm::mat4 model, toObject;
        glm::vec3 boundCenter; // world
        float boundRadius;     // world
        float metresPerUnit;

        explicit Mirror(const MirrorBody& body)
            : bvh(body.bvh), model(body.model), toObject(glm::inverse(body.model)),
              metresPerUnit(glm::length(glm::vec3(body.model[0]))) {
            const glm::vec3 lo = bvh.boundsMin(), hi = bvh.boundsMax();
            boundCenter = glm::vec3(model * glm::vec4(0.5f * (lo + hi), 1.0f));
            // A hair larger, so rounding in the transform cannot cull a grazing hit.
            boundRadius = 0.5f * glm::length(hi - lo) * metresPerUnit * 1.0001f;
        }
    };
    std::vector<Mirror> mirrors;
    const std::vector<glm::vec3>& centres;

    Obstacles(std::span<const MirrorBody> bodies, const std::vector<glm::vec3>& objectCentres)
        : mirrors(bodies.begin(), bodies.end()), centres(objectCentres) {}
};

Projectiles::Projectiles(const ProjectileSettings& settings) : settings_(settings) {}

void Projectiles::fire(const Shot& shot, double timeS) {
    if (!isFinite(shot.origin) || !isFinite(shot.direction) || shot.direction == glm::vec3(0.0f)) return;
    const auto at = std::max(step_, static_cast<std::int64_t>(std::ceil(stepsIn(std::max(timeS, 0.0)))));
    const auto after = std::upper_bound(pending_.begin(), pending_.end(), at,
                                        [](std::int64_t s, const Pending& p) { return s < p.step; });
    pending_.insert(after, {shot, at});
}

Status fireVolley(Projectiles& projectiles, glm::vec3 muzzle, std::span<const glm::vec3> targets, double timeS) {
    for (glm::vec3 at : targets)
        if (at == muzzle)
            return Error{fmt::format("--shoot-at {},{},{} is the camera's position: there is no direction to fire in",
                                     at.x, at.y, at.z)};
    for (glm::vec3 at : targets) projectiles.fire({muzzle, at - muzzle}, timeS);
    return Ok{};
}

void Projectiles::spawnDue() {
    auto due = pending_.begin();
    for (; due != pending_.end() && due->step <= step_; ++due) {
        if (settings_.maxLive == 0) continue;
        if (live_.size() >= settings_.maxLive) live_.erase(live_.begin());
        const glm::vec3 velocity = settings_.speed * glm::normalize(due->shot.direction);
        live_.push_back({due->shot.origin, velocity, step_, due->shot.origin});
        live_.back().serial = nextSerial_++;
    }
    pending_.erase(pending_.begin(), due);
}

void Projectiles::advanceTo(double timeS, const Scene& scene, std::span<const MirrorBody> mirrors,
                            std::vector<Impact>& impacts) {
    const auto target = static_cast<std::int64_t>(std::floor(stepsIn(timeS)));
    const Obstacles obstacles(mirrors, centres_);
    while (step_ < target) {
        spawnDue();
        if (live_.empty()) {
            // Nothing to move: skip to the next shot, so a long --time costs nothing.
            step_ = pending_.empty() ? target : std::min(target, pending_.front().step);
            continue;
        }
        step(scene, obstacles, impacts);
    }
    spawnDue();
}

void Projectiles::step(const Scene& scene, const Obstacles& obstacles, std::vector<Impact>& impacts) {
    const double endS = double(step_ + 1) * kProjectileStepS;
    centres_.resize(scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) centres_[i] = objectCenterAt(scene.objects[i], endS);
    std::erase_if(live_, [&](Projectile& p) { return !moveOne(p, scene, obstacles, impacts); });
    ++step_;
}

// Returns false when the projectile is gone: expired, or in the mirror.
bool Projectiles::moveOne(Projectile& p, const Scene& scene, const Obstacles& obstacles,
                          std::vector<Impact>& impacts) const {
    const double ageS = double(step_ - p.spawnStep) * kProjectileStepS;
    if (ageS + kProjectileStepS > settings_.lifetimeS) return false;
    if (p.restingOn >= 0) return std::size_t(p.restingOn) < scene.objects.size();

    const glm::vec3 p0 = p.position, p1 = positionAt(p, ageS + kProjectileStepS);
    float nearest = INFINITY;
    std::optional<MeshHit> mirrorHit;
    std::size_t hitMirror = 0;
    for (std::size_t m = 0; m < obstacles.mirrors.size(); ++m) {
        const Obstacles::Mirror& mirror = obstacles.mirrors[m];
        if (!segmentNearSphere(p0, p1, mirror.boundCenter, mirror.boundRadius)) continue;
        // The direction moves with the origin, so t stays the segment's parameter.
        const Ray ray{glm::vec3(mirror.toObject * glm::vec4(p0, 1.0f)),
                      glm::vec3(mirror.toObject * glm::vec4(p1 - p0, 0.0f))};
        // A back face is met only from inside the mirror: the shot leaves unhindered.
        const auto hit = mirror.bvh.firstHit(ray, 0.0f, 1.0f);
        if (hit && hit->frontFacing && hit->t < nearest) nearest = hit->t, mirrorHit = hit, hitMirror = m;
    }
    int object = -1;
    SegmentHit objectHit{};
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const auto hit = segmentHitsObject(p0, p1, scene.objects[i], obstacles.centres[i]);
        if (hit && hit->t < nearest) nearest = hit->t, objectHit = *hit, object = int(i);
    }
    if (object >= 0) {
        // Rest on the surface, not half inside it, and ride along if it orbits.
        const glm::vec3 contact = p0 + objectHit.t * (p1 - p0) + settings_.radius * objectHit.normal;
        p.restingOn = object;
        p.restOffset = contact - obstacles.centres[std::size_t(object)];
        p.position = contact;
        return true;
    }
    if (mirrorHit) {
        const double hitAgeS = ageS + double(mirrorHit->t) * kProjectileStepS;
        const Obstacles::Mirror& mirror = obstacles.mirrors[hitMirror];
        Impact impact;
        impact.mirror = hitMirror;
        impact.timeS = (double(step_) + double(mirrorHit->t)) * kProjectileStepS;
        impact.worldPoint = glm::vec3(mirror.model * glm::vec4(mirrorHit->position, 1.0f));
        impact.velocity = velocityAt(p, hitAgeS);
        impact.objectPoint = mirrorHit->position;
        impact.objectNormal = mirrorHit->normal;
        impact.objectDirection = glm::normalize(glm::vec3(mirror.toObject * glm::vec4(impact.velocity, 0.0f)));
        impact.metresPerUnit = mirror.metresPerUnit;
        impacts.push_back(impact);
        return false;
    }
    p.position = p1;
    return true;
}

glm::vec3 Projectiles::positionAt(const Projectile& p, double ageS) const {
    const float t = static_cast<float>(ageS);
    return p.origin + t * p.velocity - glm::vec3(0.0f, 0.5f * settings_.gravity * t * t, 0.0f);
}

glm::vec3 Projectiles::velocityAt(const Projectile& p, double ageS) const {
    return p.velocity - glm::vec3(0.0f, settings_.gravity * static_cast<float>(ageS), 0.0f);
}

std::size_t Projectiles::flyingCount() const {
    return std::size_t(std::count_if(live_.begin(), live_.end(), [](const Projectile& p) { return p.restingOn < 0; }));
}

void Projectiles::appendObjects(const Scene& scene, double timeS, std::vector<Object>& out,
                                std::vector<std::uint64_t>* serials) const {
    const double untilS = std::min(timeS, double(step_ + 1) * kProjectileStepS);
    for (const Projectile& p : live_) {
        Object o;
        o.shape = Shape::Sphere;
        o.radius = settings_.radius;
        o.color = settings_.color;
        if (p.restingOn < 0)
            o.center = positionAt(p, std::max(0.0, untilS - double(p.spawnStep) * kProjectileStepS));
        else if (std::size_t(p.restingOn) < scene.objects.size())
            o.center = objectCenterAt(scene.objects[std::size_t(p.restingOn)], timeS) + p.restOffset;
        else
            continue;
        out.push_back(o);
        if (serials) serials->push_back(p.serial);
    }
}

Crater craterFromImpact(const Impact& impact, const CraterLaw& law) {
    const float speed = glm::length(impact.velocity);
    const float scale = std::clamp(std::cbrt(speed / law.referenceSpeed), CraterLaw::kMinScale, CraterLaw::kMaxScale);
    const glm::vec3 n = impact.objectNormal, d = impact.objectDirection;
    const float cosIncidence = std::clamp(-glm::dot(d, n), 0.0f, 1.0f);
    Crater crater;
    crater.center = impact.objectPoint;
    crater.normal = n;
    crater.radius = law.radius * scale / impact.metresPerUnit;
    crater.depth = law.depth * scale * std::sqrt(cosIncidence) / impact.metresPerUnit;
    crater.stretch = std::min(1.0f / std::max(cosIncidence, 1e-6f), CraterLaw::kMaxStretch);
    const glm::vec3 track = d - glm::dot(d, n) * n;
    crater.along = glm::dot(track, track) > 1e-12f ? glm::normalize(track) : anyPerpendicular(n);
    return crater;
}

int Trigger::fires(double timeS) {
    if (pulls_ > 0) {
        nextS_ = timeS + intervalS_;
        return std::exchange(pulls_, 0);
    }
    if (!held_ || timeS < nextS_) return 0;
    // Keep the rate exact while frames keep up; after a stall resume from
    // now, rather than fire the shots missed in a burst.
    const bool onTime = nextS_ + intervalS_ > timeS;
    nextS_ = onTime ? nextS_ + intervalS_ : timeS + intervalS_;
    return 1;
}

} // namespace dimple
