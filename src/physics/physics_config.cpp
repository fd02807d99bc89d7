#include "physics/physics_config.h"

#include "scene/scripted_paths.h"

namespace tribbles {

ScriptedPathDesc default_scripted_path(const Room& room) {
    // The loop the camera flight was laid out to look at (scene/scripted_paths),
    // at the speed and phase it was laid out with.
    const PathMotion motion = special_tribble_motion(room);
    ScriptedPathDesc d;
    d.control_points = special_tribble_points(room);
    d.speed = float(motion.speed);
    d.radius = kSpecialTribbleRadius;
    d.start_distance = motion.start;
    return d;
}

PhysicsDesc physics_desc_from(const PhysicsTunables& t, std::uint64_t seed, int tribbles, const Room& room) {
    PhysicsDesc d;
    d.seed = seed;
    d.tribbles = tribbles;
    d.room = room;
    d.hz = t.hz;
    d.solver_iterations = t.iterations;
    d.sleeping = t.sleep;
    d.ccd = t.ccd;
    d.jumps.scale = t.jump_scale;
    d.jumps.beat_boost = t.beat_boost;
    if (t.scripted) d.scripted = default_scripted_path(room);
    return d;
}

KeepClear camera_keep_clear(const glm::vec3& eye, const glm::vec3& forward) {
    return {glm::dvec3(eye + 2.0f * forward), 2.2};
}


TunableTable<PhysicsTunables> physics_tunable_table() {
    using T = PhysicsTunables;
    return {
        // member        name                  min max   low  med  ref
        {&T::hz,         "physics.hz",         30, 1000, {120, 120, 120},
         "physics steps per simulated second: smaller steps, less penetration, more CPU"},
        {&T::max_steps,  "physics.max_steps",  1,  100,  {16,  16,  16},
         "most physics steps one frame may catch up; beyond it time is dropped (no spiral of death)"},
        {&T::iterations, "physics.iterations", 1,  100,  {8,   10,  30},
         "solver sweeps per step: firmer stacks and crowds, more CPU per step"},
        {&T::sleep,      "physics.sleep",      0,  1,    {1,   1,   1},
         "let tribbles at rest sleep (skipped by the solver) until something touches them"},
        {&T::ccd,        "physics.ccd",        0,  1,    {1,   1,   1},
         "swept-sphere collision for bodies moving over half their radius per step: no tunnelling"},
        {&T::jump_scale, "physics.jump_scale", 0,  100,  {1,   1,   1},
         "take-off speed of every jump times this; 0 switches jumping off (a stress knob, not quality)"},
        {&T::beat_boost, "physics.beat_boost", 0,  4,    {0.6, 0.6, 0.6},
         "jumps start this much faster at full beat energy (0: the music does not move them)"},
        {&T::scripted,   "physics.scripted",   0,  1,    {1,   1,   1},
         "the special tribble: a kinematic ball rolling along a closed B-spline through the crowd"},
    };
}

} // namespace tribbles
