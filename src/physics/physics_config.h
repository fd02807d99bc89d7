// What the physics world is asked to simulate: rates and solver effort (the
// physics.* tunables), the tribbles' material, and how they jump. Plain values
// with defaults, so tests and the benchmark build a world without a registry.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/tunable.h"
#include "scene/room.h"

namespace tribbles {

// The physics knobs (physics.*); defaults are the `high` preset, and
// PhysicsDesc, JumpConfig and the demo's clock take theirs from here.
struct PhysicsTunables {
    int hz = 120;              // physics.hz: fixed steps per simulated second
    int max_steps = 16;        // physics.max_steps: most steps one frame catches up
    int iterations = 10;       // physics.iterations: solver sweeps per step
    bool sleep = true;         // physics.sleep
    bool ccd = true;           // physics.ccd
    float jump_scale = 1;      // physics.jump_scale: times every take-off speed
    float beat_boost = 0.6f;   // physics.beat_boost
    bool scripted = true;      // physics.scripted: the special tribble
};
TunableTable<PhysicsTunables> physics_tunable_table();

// Bouncy but not rubber: they hop two or three times after a landing, then
// roll to a stop within about a second. Bullet multiplies the restitutions
// of the two bodies in contact and combines frictions the same way.
struct TribbleMaterial {
    float radius_min = 0.25f, radius_max = 0.45f; // metres, drawn uniformly per tribble
    float density = 80.0f;         // kg/m^3: a fluffy ball, 5..30 kg
    float restitution = 0.7f;      // times the floor's 0.6: 0.42, two visible hops after a landing
    float friction = 0.6f;
    float rolling_friction = 0.04f; // stops rolling within a couple of metres
    float spinning_friction = 0.02f;
    float linear_damping = 0.05f;   // fraction of velocity lost per second (air drag)
    float angular_damping = 0.3f;
};

// Seeded jumps: each tribble that stands on something, has nothing on top of
// it and has come (nearly) to rest jumps when its own timer runs out.
struct JumpConfig {
    float scale = PhysicsTunables{}.jump_scale; // multiplies every take-off speed; 0: no jumps
    float speed_min = 3.0f, speed_max = 5.5f;          // take-off speed, m/s
    float elevation_min = 0.95f, elevation_max = 1.48f; // radians above the floor (55..85 degrees)
    float interval_min = 2.0f, interval_max = 6.0f;    // seconds from one jump to the next
    float first_max = 3.0f;          // first jumps spread over [0.2, first_max] s
    float settle_speed = 1.0f;       // m/s: faster tribbles are still moving and wait
    float beat_boost = PhysicsTunables{}.beat_boost; // take-off speed times (1 + beat_boost * beat energy)
};

// The "special tribble": a kinematic sphere moved along a closed B-spline at
// constant speed, which the others bump into. Control points are data (the
// camera issue may supply them); the curve stays inside their convex hull.
struct ScriptedPathDesc {
    std::vector<glm::vec3> control_points; // >= 4, world metres
    float speed = 1.2f;                    // m/s along the curve
    float radius = 0.42f;
    double start_distance = 0;             // arc length where it starts
};

// A sphere no tribble may start in.
struct KeepClear {
    glm::dvec3 center{0};
    double radius = 0;
};

struct PhysicsDesc {
    std::uint64_t seed = 1;
    int tribbles = 24;
    Room room;
    double hz = PhysicsTunables{}.hz;                    // fixed steps per simulated second
    int solver_iterations = PhysicsTunables{}.iterations; // sequential-impulse sweeps per step
    bool sleeping = PhysicsTunables{}.sleep;              // let Bullet skip bodies at rest
    bool ccd = PhysicsTunables{}.ccd;                     // continuous collision for fast bodies
    bool projection = true;     // push deep overlaps out after each step (the benchmark turns it off to compare)
    TribbleMaterial material;
    JumpConfig jumps;
    std::optional<ScriptedPathDesc> scripted; // unset: no special tribble
    std::vector<KeepClear> keep_clear;        // e.g. around the camera's start (the special tribble's is added)
};

// A loop across the floor, kept about two metres off the walls so the special
// tribble cannot pin a tribble against one.
ScriptedPathDesc default_scripted_path(const Room& room);

// The desc the demo runs with: the physics.* tunables over the defaults.
PhysicsDesc physics_desc_from(const PhysicsTunables& tunables, std::uint64_t seed, int tribbles, const Room& room);

// The space just in front of a camera at `eye` looking along unit `forward`,
// kept free at the start so the first frames do not open on a tribble
// filling the view.
KeepClear camera_keep_clear(const glm::vec3& eye, const glm::vec3& forward);

} // namespace tribbles
