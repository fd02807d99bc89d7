// Scripted movements on the demo clock: closed uniform cubic B-splines
// (core/closed_bspline.h) travelled at constant speed by arc length. The
// camera flight (the benchmark's fixed path) and the special tribble's loop are
// data here, so camera, physics and tests all read the same curves.
#pragma once
#include "core/closed_bspline.h"
#include "scene/room.h"

namespace tribbles {

// A point moving along a closed path at constant speed: a pure function of
// time, so any frame can be evaluated on its own (deterministic, seekable).
struct PathMotion {
    ClosedBSpline path;
    double speed = 1.0;  // metres per second along the curve
    double start = 0.0;  // arc length at t = 0

    double period() const { return path.length() / speed; }
    glm::vec3 position(double t) const { return path.position(parameter(t)); }
    glm::vec3 velocity(double t) const; // speed times the unit tangent
    double parameter(double t) const;   // spline parameter u at time t
};

// One loop of the camera flight takes this long; the special tribble laps its
// own loop in the same time, so the flight (which looks at it) always finds it
// where the two were laid out to meet.
constexpr double kFlightPeriodSeconds = 36.0;

// The camera flight: a figure eight that passes low through the middle of the
// room twice and swings out over the walls in two wide lobes (east low, west
// high for an overview of the shadows). Clears every wall by more than 0.9 m.
PathMotion camera_flight_motion(const Room& room);

// The special tribble: a kinematic body the others bump into, rolling on the
// floor (centre at y = radius) along a wobbly loop around the room's middle,
// at least 1 m from every wall. kSpecialTribbleRadius is the size it was
// laid out for.
constexpr float kSpecialTribbleRadius = 0.55f;
PathMotion special_tribble_motion(const Room& room, float radius = kSpecialTribbleRadius);
// Its control points (what physics moves the kinematic body along).
std::vector<glm::vec3> special_tribble_points(const Room& room, float radius = kSpecialTribbleRadius);

} // namespace tribbles
