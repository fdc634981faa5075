#pragma once
// Projectiles on a fixed time step. The frame rate decides how many steps
// run per frame, never how long a step is, and shots start on step
// boundaries, so the same shots land on the same points, bit for bit, at 30
// or 300 frames a second. Each step sweeps the segment a projectile travels
// against the mirror's mesh and the scene's shapes, so no speed passes
// through. The mirrors arrive as their BVHs and model matrices: sim/ knows
// nothing of the renderer.

#include "core/result.h"
#include "scene/scene.h"
#include "sim/crater.h"
#include "sim/mesh_bvh.h"
#include "sim/picking.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace dimple {

// 240 Hz: a 20 m/s shot moves 8 cm a step. Positions come from the
// closed-form trajectory at each step, so nothing drifts; the straight chord
// between two steps departs from the arc by g dt^2 / 8, 0.02 mm at 9.81 m/s^2.
inline constexpr double kProjectileStepS = 1.0 / 240.0;

inline constexpr float kDefaultProjectileSpeed = 20.0f; // m/s, leaving the muzzle
inline constexpr float kStandardGravity = 9.81f;        // m/s^2

struct ProjectileSettings {
    float speed = kDefaultProjectileSpeed;
    float gravity = kStandardGravity; // along -Y
    double lifetimeS = 4.0;           // then it vanishes, flying or resting
    std::size_t maxLive = 1024;       // one more shot removes the oldest
    float radius = 0.05f;             // drawn size, metres; collisions use the centre point
    glm::vec3 color{1.0f, 0.2f, 0.55f};
};

struct Shot {
    glm::vec3 origin;
    glm::vec3 direction; // need not be unit; zero or non-finite: no shot
};

// Where a projectile struck a mirror.
struct Impact {
    std::size_t mirror; // which: an index into the mirrors it was advanced against
    double timeS;
    glm::vec3 worldPoint;      // on the mesh, moved to world space
    glm::vec3 velocity;        // world, m/s, at the moment of impact
    glm::vec3 objectPoint;     // mirror object space, on the mesh
    glm::vec3 objectNormal;    // unit, outward (the mesh's interpolated normal)
    glm::vec3 objectDirection; // unit, the direction of travel in object space
    float metresPerUnit;       // the mirror's (uniform) scale
};

class Projectiles {
public:
    explicit Projectiles(const ProjectileSettings& settings = {});

    // Fires at the first step at or after timeS, or the next one when that
    // has passed.
    void fire(const Shot& shot, double timeS);

    // Runs every step that ends at or before timeS. Appends the hits on the
    // mirrors in the order they happened (a shot hits the first mirror on
    // its way); the projectiles that made them are gone.
    void advanceTo(double timeS, const Scene& scene, std::span<const MirrorBody> mirrors, std::vector<Impact>& impacts);

    // Small lit spheres where the projectiles are at timeS (no later than one
    // step past the last one run), for FrameContext::transientObjects; and,
    // given `serials`, each one's serial number, for FrameContext::transientIds.
    void appendObjects(const Scene& scene, double timeS, std::vector<Object>& out,
                       std::vector<std::uint64_t>* serials = nullptr) const;

    double time() const { return double(step_) * kProjectileStepS; }
    std::size_t liveCount() const { return live_.size(); }
    std::size_t flyingCount() const;
    const ProjectileSettings& settings() const { return settings_; }

private:
    struct Projectile {
        glm::vec3 origin;
        glm::vec3 velocity; // at the muzzle
        std::int64_t spawnStep;
        glm::vec3 position;         // at the last step run
        int restingOn = -1;         // index into scene.objects; -1 while flying
        glm::vec3 restOffset{0.0f}; // from that object's centre
        std::uint64_t serial = 0;   // counts the shots fired: a projectile's own, whoever leaves before it
    };
    struct Pending {
        Shot shot;
        std::int64_t step;
    };
    struct Obstacles;

    void spawnDue();
    void step(const Scene& scene, const Obstacles& obstacles, std::vector<Impact>& impacts);
    bool moveOne(Projectile& p, const Scene& scene, const Obstacles& obstacles, std::vector<Impact>& impacts) const;
    glm::vec3 positionAt(const Projectile& p, double ageS) const;
    glm::vec3 velocityAt(const Projectile& p, double ageS) const;

    ProjectileSettings settings_;
    std::int64_t step_ = 0;
    std::uint64_t nextSerial_ = 0;
    std::vector<Pending> pending_;   // by step, then in the order fired
    std::vector<Projectile> live_;   // oldest first
    std::vector<glm::vec3> centres_; // scene objects at the end of the current step
};

// A volley: one shot from `muzzle` toward each of `targets` (world points),
// all fired at timeS: --shoot-at, in the window and in `dimple render`
// alike. A target at the muzzle gives no direction: then it fails, naming
// it, and fires nothing.
Status fireVolley(Projectiles& projectiles, glm::vec3 muzzle, std::span<const glm::vec3> targets, double timeS);

// The crater an impact makes. Size follows the cube root of the impact
// speed, relative to the crater `radius`/`depth` a head-on hit at
// `referenceSpeed` makes, clamped to [kMinScale, kMaxScale]; a grazing hit
// at incidence angle theta (from the normal) stretches it by 1 / cos(theta)
// along its track (at most kMaxStretch) and is shallower by sqrt(cos(theta)).
struct CraterLaw {
    float referenceSpeed = kDefaultProjectileSpeed; // m/s
    float radius = kDefaultCraterRadiusM;
    float depth = kDefaultCraterDepthM;
    static constexpr float kMinScale = 0.25f, kMaxScale = 3.0f, kMaxStretch = 3.0f;
};
Crater craterFromImpact(const Impact& impact, const CraterLaw& law);

// A held trigger: each pull fires once, at once, then the trigger fires at
// a fixed rate while held. Pulls and releases come as events, so a pull
// released before the frame that reads it (a quick click, a trackpad tap)
// still fires.
class Trigger {
public:
    explicit Trigger(double shotsPerSecond = 8.0) : intervalS_(1.0 / shotsPerSecond) {}
    void pull() {
        ++pulls_;
        held_ = true;
    }
    void release() { held_ = false; }
    // The shots due at timeS: one per pull since the last call, else the
    // held trigger's next, if it is due.
    int fires(double timeS);

private:
    double intervalS_;
    double nextS_ = 0.0;
    int pulls_ = 0;
    bool held_ = false;
};

} // namespace dimple
