#include "camera/flight_camera.h"

namespace tribbles {

FlightCamera::FlightCamera(const Room& room)
    : eye(camera_flight_motion(room)), action(special_tribble_motion(room)) {}

glm::vec3 FlightCamera::look_target(double t) const { return action.position(t); }

CameraPose FlightCamera::pose_at(double t) const { return look_at_pose(eye.position(t), look_target(t)); }

} // namespace tribbles
