// The camera flight: the eye rides the closed B-spline of
// scene/scripted_paths.h at constant speed by arc length and looks at the
// action: the special tribble ploughing through the crowd. Both curves are C2
// functions of the demo clock, laid out together so the look-at stays far
// (>= 3.4 m) and turns slowly (<= 0.85 rad/s); the whole flight is a pure
// function of time: deterministic to the bit, any frame can be rendered on
// its own. It is the benchmark's fixed path.
#pragma once
#include "camera/camera_pose.h"
#include "scene/scripted_paths.h"

namespace tribbles {

struct FlightCamera {
    explicit FlightCamera(const Room& room);

    PathMotion eye;     // where the camera goes
    PathMotion action;  // what it watches: the special tribble's loop (its centre)

    glm::vec3 look_target(double t) const;
    CameraPose pose_at(double t) const;
};

} // namespace tribbles
