// The Bullet world: a static room (floor, walls carried up to an invisible
// lid), one btSphereShape body per tribble, and the scripted special tribble
// as a kinematic body. step() advances exactly one fixed step of 1/hz; the
// app's FixedStepClock decides how many per frame and interpolate() blends the
// last two states for rendering. Bullet's types stay inside physics_world.cpp
// (single or double precision is a build option), so nothing else needs them.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "physics/physics_config.h"
#include "physics/physics_stats.h"
#include "scene/body_instance.h"

namespace tribbles {

struct BodyState {
    glm::dvec3 position{0}, velocity{0}, angular_velocity{0};
    glm::dquat orientation{1, 0, 0, 0};
    double radius = 0, mass = 0; // mass 0: the kinematic special tribble
    bool awake = false;
};

class PhysicsWorld {
public:
    PhysicsWorld();
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld&) = delete;
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;

    // Builds the world; false with one line in *error for a bad desc (a
    // special tribble's path that leaves the room). Call once.
    bool init(const PhysicsDesc& desc, std::string* error);

    // The music's beat energy, 0..1 (clamped; NaN counts as 0), read by every
    // jump that starts from now on: take-off speed times 1 + beat_boost * energy.
    void set_beat_energy(float energy);

    // One fixed step: start due jumps, move the special tribble, step Bullet,
    // then check every body (NaN, escape, speed) and sample its velocity.
    // Allocates nothing once Bullet's pools have grown to the scene.
    void step();

    // Bodies between the last two steps (alpha in [0,1]): tribbles first,
    // then the special tribble. Resizes *out to body_count() (no allocation
    // once it has that capacity).
    void interpolate(double alpha, std::vector<BodyInstance>* out) const;

    double step_seconds() const;
    double sim_time() const; // steps * step_seconds(), never accumulated
    int tribble_count() const;
    int body_count() const; // tribbles plus the special tribble, if any
    BodyState body(int i) const;
    const glm::vec3& velocity_mean(int i) const;
    // Every body's position, orientation and velocities, for bit-exact
    // comparison of two runs.
    void snapshot(std::vector<double>* out) const;
    // Joules over the dynamic tribbles: kinetic (linear and rotational) plus
    // potential above the floor.
    double total_energy() const;
    double injected_energy() const; // kinetic energy the jumps have added
    double deepest_contact() const;  // metres, deepest contact of the last step
    const PhysicsStats& stats() const;
    // The --stats "physics" members: the counters plus what was simulated.
    void write_stats(JsonWriter& j) const;
    const Room& room() const; // as simulated: the lid is raised if the spawn needs it
    static const char* precision(); // "float" or "double": which Bullet this build uses

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace tribbles
