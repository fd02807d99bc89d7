#include "physics/scripted_mover.h"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

namespace tribbles {

bool ScriptedMover::init(const ScriptedPathDesc& desc, const Room& room, std::string* error) {
    if (desc.control_points.size() < 4) {
        *error = "the special tribble's path needs at least 4 control points";
        return false;
    }
    if (!(desc.radius > 0) || !std::isfinite(desc.speed) || !std::isfinite(desc.radius)) {
        *error = "the special tribble needs a positive radius and a finite speed";
        return false;
    }
    const float r = desc.radius;
    for (std::size_t i = 0; i < desc.control_points.size(); ++i) {
        const glm::vec3& p = desc.control_points[i];
        const bool inside = std::fabs(p.x) <= room.half_width - r && std::fabs(p.z) <= room.half_depth - r &&
                            p.y >= r && p.y <= room.lid_height - r; // NaN compares false: caught too
        if (!inside) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "the special tribble's path point %zu (%g, %g, %g) leaves no room for its %g m radius",
                          i, double(p.x), double(p.y), double(p.z), double(r));
            *error = text;
            return false;
        }
    }
    spline_.emplace(desc.control_points);
    speed_ = desc.speed;
    radius_ = desc.radius;
    distance_ = std::fmod(std::max(0.0, desc.start_distance), spline_->length());
    position_ = glm::dvec3(spline_->position_at_distance(distance_));
    orientation_ = glm::dquat(1, 0, 0, 0);
    return true;
}

void ScriptedMover::advance(double distance) {
    // Kept modulo the loop's length, so hours of travel lose no precision.
    distance_ = std::fmod(distance_ + std::max(0.0, distance), spline_->length());
    const glm::dvec3 next(spline_->position_at_distance(distance_));
    // Rolling without slipping: axis up x motion, angle distance / radius.
    const glm::dvec3 motion(next.x - position_.x, 0, next.z - position_.z);
    const double rolled = glm::length(motion);
    if (rolled > 1e-12) {
        const glm::dvec3 axis = glm::cross(glm::dvec3(0, 1, 0), motion) / rolled;
        orientation_ = glm::normalize(glm::angleAxis(rolled / radius_, axis) * orientation_);
    }
    position_ = next;
}

} // namespace tribbles
