#include "scene/scripted_paths.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {

double PathMotion::parameter(double t) const { return path.parameter_at_distance(start + speed * t); }

glm::vec3 PathMotion::velocity(double t) const {
    const glm::vec3 d = path.derivative(parameter(t));
    const float len = glm::length(d);
    return len > 0 ? d * float(speed / len) : glm::vec3(0);
}

namespace {

// Control points are laid out for the default 12 m x 12 m room and scaled with
// its floor size, so a differently sized room keeps the same choreography.
glm::vec3 in_room(const Room& room, float x, float y, float z) {
    return {x * room.half_width / 6.0f, y, z * room.half_depth / 6.0f};
}

} // namespace

PathMotion camera_flight_motion(const Room& room) {
    // A figure eight seen from above. The two passes through the middle cross
    // at different heights; each lobe leaves the room over a corner, high
    // enough above the 2 m walls that the view looks down over them.
    const float h = room.wall_height - 2.0f; // the heights below assume 2 m walls
    std::vector<glm::vec3> points = {
        in_room(room, 0.0f, 1.35f, 0.0f),         // the middle, low: fur up close
        in_room(room, 3.6f, 2.1f + h, -3.4f),
        in_room(room, 8.4f, 3.9f + h, -7.0f),     // out over the north-east corner
        in_room(room, 11.0f, 4.2f + h, 0.0f),     // east lobe: a low look over the wall
        in_room(room, 8.4f, 3.9f + h, 7.0f),      // back over the south-east corner
        in_room(room, 3.6f, 2.3f + h, 3.4f),
        in_room(room, 0.0f, 1.9f, 0.0f),          // the middle again, a little higher
        in_room(room, -3.6f, 2.5f + h, -3.4f),
        in_room(room, -8.6f, 5.2f + h, -7.2f),    // up over the north-west corner
        in_room(room, -11.5f, 6.6f + h, 0.0f),    // west lobe: high, the shadows from above
        in_room(room, -8.6f, 5.0f + h, 7.2f),
        in_room(room, -3.6f, 2.2f + h, 3.4f),
    };
    PathMotion m{ClosedBSpline(std::move(points)), 1.0, 0.0};
    m.speed = m.path.length() / kFlightPeriodSeconds;
    return m;
}

std::vector<glm::vec3> special_tribble_points(const Room& room, float radius) {
    // A four-petal rosette around the middle: it sweeps through the crowd
    // instead of circling one spot, and turns gently (radius of curvature far
    // above its own size) so it pushes others rather than spinning in place.
    std::vector<glm::vec3> points;
    const int n = 8;
    for (int i = 0; i < n; ++i) {
        const float a = float(i) * 6.2831853f / n;
        const float r = (i % 2 == 0) ? 4.6f : 3.6f;
        points.push_back(in_room(room, r * std::cos(a), radius, r * std::sin(a)));
    }
    return points;
}

PathMotion special_tribble_motion(const Room& room, float radius) {
    PathMotion m{ClosedBSpline(special_tribble_points(room, radius)), 1.0, 0.0};
    m.speed = m.path.length() / kFlightPeriodSeconds; // one lap per flight, ~0.65 m/s
    // Where it is at t = 0, chosen together with the flight: the flight looks
    // at it, and with this phase it is never nearer the eye than 3.4 m and
    // the view never turns faster than 0.85 rad/s (searched over 32 phases).
    m.start = 0.25 * m.path.length();
    return m;
}

} // namespace tribbles
