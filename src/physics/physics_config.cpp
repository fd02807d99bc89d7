#include "physics/physics_config.h"

#include "core/settings.h"

namespace tribbles {

ScriptedPathDesc default_scripted_path(const Room& room) {
    ScriptedPathDesc d;
    // A lopsided loop (a bean) about two metres inside the walls, so the
    // special tribble cannot pin anyone against a wall: long straights for
    // the crowd to gather on, two bends to swing through it.
    const float x = room.half_width - 2.0f, z = room.half_depth - 2.0f, y = d.radius;
    d.control_points = {{-x, y, -z}, {0, y, -z * 0.55f}, {x, y, -z}, {x * 0.6f, y, 0},
                        {x, y, z},   {0, y, z * 0.7f},   {-x, y, z}, {-x * 0.45f, y, 0}};
    return d;
}

PhysicsDesc physics_desc_from_settings(const Settings& s, std::uint64_t seed, int tribbles, const Room& room) {
    PhysicsDesc d;
    d.seed = seed;
    d.tribbles = tribbles;
    d.room = room;
    d.hz = s.get("physics.hz");
    d.solver_iterations = s.get_int("physics.iterations");
    d.sleeping = s.get_bool("physics.sleep");
    d.ccd = s.get_bool("physics.ccd");
    d.jumps.scale = s.get_float("physics.jump_scale");
    d.jumps.beat_boost = s.get_float("physics.beat_boost");
    if (s.get_bool("physics.scripted")) d.scripted = default_scripted_path(room);
    return d;
}

KeepClear camera_keep_clear(const glm::vec3& eye, const glm::vec3& forward) {
    return {glm::dvec3(eye + 2.0f * forward), 2.2};
}

} // namespace tribbles
