// The special tribble's script: a closed uniform cubic B-spline walked at
// constant speed through its arc-length table (position_at_distance), and an
// orientation that rolls without slipping along the horizontal motion, so it
// looks like a ball rolling, not one sliding. Pure logic; the world turns the
// poses into a kinematic Bullet body each step.
#pragma once
#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "core/closed_bspline.h"
#include "physics/physics_config.h"
#include "scene/room.h"

namespace tribbles {

class ScriptedMover {
public:
    // Fails (one line in *error) if the path has fewer than 4 control points,
    // a non-finite one, or one the sphere would not fit at inside the room:
    // the curve lies in the control points' convex hull, so then it fits too.
    bool init(const ScriptedPathDesc& desc, const Room& room, std::string* error);

    double radius() const { return radius_; }
    double speed() const { return speed_; }
    double length() const { return spline_->length(); }
    // Moves `distance` metres on along the curve (>= 0) and rolls the ball.
    void advance(double distance);
    double distance() const { return distance_; } // travelled, modulo the loop's length
    const glm::dvec3& position() const { return position_; }
    const glm::dquat& orientation() const { return orientation_; }

private:
    std::optional<ClosedBSpline> spline_;
    double speed_ = 0, radius_ = 0, distance_ = 0;
    glm::dvec3 position_{0};
    glm::dquat orientation_{1, 0, 0, 0};
};

} // namespace tribbles
