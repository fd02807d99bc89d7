// Inside PhysicsWorld: the Bullet objects and the per-body arrays, shared by
// the two files that work on them (physics_world.cpp builds the world and
// answers questions; step_passes.cpp runs the bookkeeping of every step).
// Only those two include it: it is where Bullet's types live.
#pragma once
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "physics/jump_planner.h"
#include "physics/physics_world.h"
#include "physics/scripted_mover.h"
#include "physics/velocity_history.h"
#include "scene/gravity.h"

namespace tribbles {
namespace physics_detail {

// Contacts closer than this count as touching when deciding who stands on whom.
inline constexpr btScalar kTouching = btScalar(0.005);
// Below these speeds (m/s, rad/s) for kDeactivationTime a body falls asleep.
// Lower than Bullet's defaults (0.8, 1.0) so a slowly rolling tribble is not
// frozen mid-roll.
inline constexpr btScalar kSleepLinear = btScalar(0.15), kSleepAngular = btScalar(0.3);
// CCD kicks in when a step moves a body more than this fraction of its radius.
inline constexpr double kCcdFraction = 0.5;
// The special tribble yields to a jammed crowd: full speed while the deepest
// contact in the world is below the first depth, standing still beyond the
// second. A kinematic body is an unstoppable force; without this it would
// crush a pile of 1000 tribbles against the floor.
inline constexpr double kYieldStart = 0.012, kYieldStop = 0.02;
// Bullet's one global sleep timer (seconds below the thresholds before a body
// sleeps); its default of 2 s would keep hopping tribbles awake for good.
inline constexpr btScalar kDeactivationTime = btScalar(0.6);
// Overlap left after the post-step projection: enough that the next step's
// narrowphase still sees the contact (and bounces it), small enough to hide.
inline constexpr double kProjectionSlop = 0.01;
// Gauss-Seidel passes of that projection: a second pass settles what the
// first pushed into a third body (falling layers of a crowd).
inline constexpr int kProjectionPasses = 2;

struct StaticMaterial {
    float restitution, friction;
};
inline constexpr StaticMaterial kFloor{0.6f, 0.8f}, kWall{0.5f, 0.5f}, kLid{0.3f, 0.3f};

inline btVector3 to_bt(const glm::dvec3& v) { return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z)); }
inline btQuaternion to_bt(const glm::dquat& q) { return btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)); }
inline glm::dvec3 to_glm(const btVector3& v) { return {double(v.x()), double(v.y()), double(v.z())}; }
inline glm::dquat to_glm(const btQuaternion& q) { return glm::dquat(double(q.w()), double(q.x()), double(q.y()), double(q.z())); }
inline bool finite(const btVector3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
inline bool finite(const btQuaternion& q) {
    return std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()) && std::isfinite(q.w());
}

} // namespace physics_detail

struct PhysicsWorld::Impl {
    using StaticMaterial = physics_detail::StaticMaterial;
    PhysicsDesc desc;
    Room room;
    int tribbles = 0;
    double dt = 1.0 / 120.0;
    std::uint64_t steps = 0;
    float beat = 0;

    // Bullet, in construction order; ~Impl takes the bodies out of the world
    // before anything is destroyed.
    std::unique_ptr<btDefaultCollisionConfiguration> config;
    std::unique_ptr<btCollisionDispatcher> dispatcher;
    std::unique_ptr<btAxisSweep3> broadphase;
    std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
    std::unique_ptr<btDiscreteDynamicsWorld> world;
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> statics;
    struct Plane {
        glm::dvec3 normal; // unit, into the room
        double offset;     // normal . p = offset on the plane
    };
    std::vector<Plane> planes; // static k has user index -2 - k
    std::vector<std::unique_ptr<btRigidBody>> bodies; // tribbles, then the special tribble

    // Per body, in the order of `bodies`.
    std::vector<double> radius, mass, inv_mass;
    std::vector<glm::vec3> color;
    std::vector<glm::dvec3> spawn;
    std::vector<glm::dvec3> prev_pos, cur_pos;
    std::vector<glm::dquat> prev_rot, cur_rot;
    std::vector<VelocityHistory> history;
    // Per tribble, from the last step's contacts.
    std::vector<std::uint8_t> supported, covered;

    JumpPlanner jumps;
    std::optional<ScriptedMover> scripted;
    PhysicsStats stats;
    double injected = 0, deepest = 0;

    ~Impl() {
        if (!world) return;
        for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) world->removeRigidBody(it->get());
        for (auto it = statics.rbegin(); it != statics.rend(); ++it) world->removeRigidBody(it->get());
    }

    bool init(const PhysicsDesc& d, std::string* error);
    void add_room();
    void add_plane(const glm::dvec3& normal, double offset, const StaticMaterial& m);
    btRigidBody* add_sphere(double r, double m, const glm::dvec3& p, int index);
    void start_jumps(double now);
    void project_overlaps();
    void scan_contacts();
    void check_bodies();
    void reset_body(int i);
};

} // namespace tribbles
