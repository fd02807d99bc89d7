// When and how each tribble jumps: a seeded timer per tribble and a seeded
// take-off velocity (azimuth, elevation, speed), scaled up by the music's beat
// energy. Each tribble draws from its own random stream, so one tribble
// waiting longer to land never shifts another's jumps. Pure logic: the world
// decides who may jump (standing, uncovered, at rest) and applies the impulse.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/rng.h"
#include "physics/physics_config.h"
#include "scene/room.h"

namespace tribbles {

class JumpPlanner {
public:
    void init(std::uint64_t seed, int count, const JumpConfig& config);
    bool enabled() const { return config_.scale > 0; }
    // Tribble i's timer has run out at simulated time `now` (seconds).
    bool due(int i, double now) const { return enabled() && now >= next_[std::size_t(i)]; }
    // The velocity change of tribble i's jump from `position`, beat in 0..1;
    // schedules its next jump. Near a wall the horizontal part turns away
    // from it, so tribbles hop back into the room instead of into the wall.
    glm::dvec3 take_off(int i, double now, const glm::dvec3& position, const Room& room, float beat);
    double next_time(int i) const { return next_[std::size_t(i)]; }

private:
    JumpConfig config_;
    std::vector<Rng> rng_;
    std::vector<double> next_;
};

} // namespace tribbles
