#include "physics/jump_planner.h"

#include <algorithm>
#include <cmath>

namespace tribbles {
namespace {
constexpr double kTwoPi = 6.283185307179586;
// Within this distance of a wall a jump never heads into it.
constexpr double kWallAvoidance = 1.5;
} // namespace

void JumpPlanner::init(std::uint64_t seed, int count, const JumpConfig& config) {
    config_ = config;
    const Rng base = Rng(seed).fork(0x1ab);
    rng_.clear();
    next_.clear();
    rng_.reserve(std::size_t(count));
    next_.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        rng_.push_back(base.fork(std::uint64_t(i) + 1));
        next_.push_back(rng_.back().uniform(0.2f, std::max(0.2f, config.first_max)));
    }
}

glm::dvec3 JumpPlanner::take_off(int i, double now, const glm::dvec3& position, const Room& room, float beat) {
    Rng& rng = rng_[std::size_t(i)];
    const double azimuth = rng.uniform_double() * kTwoPi;
    const double elevation = rng.uniform(config_.elevation_min, config_.elevation_max);
    const double strength = 1.0 + double(config_.beat_boost) * std::clamp(double(beat), 0.0, 1.0);
    const double speed = rng.uniform(config_.speed_min, config_.speed_max) * config_.scale * strength;
    next_[std::size_t(i)] = now + rng.uniform(config_.interval_min, config_.interval_max);

    glm::dvec3 dir(std::cos(azimuth) * std::cos(elevation), std::sin(elevation),
                   std::sin(azimuth) * std::cos(elevation));
    if (position.x > room.half_width - kWallAvoidance) dir.x = -std::fabs(dir.x);
    if (position.x < -room.half_width + kWallAvoidance) dir.x = std::fabs(dir.x);
    if (position.z > room.half_depth - kWallAvoidance) dir.z = -std::fabs(dir.z);
    if (position.z < -room.half_depth + kWallAvoidance) dir.z = std::fabs(dir.z);
    return dir * speed;
}

} // namespace tribbles
