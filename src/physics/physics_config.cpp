#include "physics/physics_config.h"

#include "core/settings.h"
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
