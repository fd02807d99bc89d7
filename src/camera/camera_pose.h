// Where a camera is and where it looks, as position + yaw + pitch: a basis
// without roll by construction, shared by every camera mode so modes can be
// blended (position linearly, yaw the short way round, pitch linearly).
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tribbles {

// Pitch stops ~2.3 degrees short of straight up/down: lookAt's up vector and
// the yaw angle stay well defined.
constexpr float kMaxPitch = 1.53f;

struct CameraPose {
    glm::vec3 position{0};
    float yaw = 0;   // radians, 0 looks along -z, positive turns right (towards +x)
    float pitch = 0; // radians, positive looks up, |pitch| <= kMaxPitch
};

glm::vec3 pose_forward(const CameraPose& pose);
glm::vec3 pose_right(const CameraPose& pose); // horizontal
glm::mat4 pose_view_matrix(const CameraPose& pose);

// The pose at `eye` looking at `target`; keeps `fallback_yaw` when the target
// is straight above or below (or on top of the eye).
CameraPose look_at_pose(const glm::vec3& eye, const glm::vec3& target, float fallback_yaw = 0);

// Angle in (-pi, pi].
float wrap_angle(float radians);

// 0..1 -> 0..1 with zero first and second derivative at both ends (Perlin's
// smootherstep): a blend weight that starts and stops without a jolt.
float smootherstep(float x);

// a at w = 0, b at w = 1. `yaw_turn` is the signed yaw from a to b; callers
// choose it once per blend (see CameraRig) so the turn never flips side.
CameraPose blend_poses(const CameraPose& a, const CameraPose& b, float w, float yaw_turn);

} // namespace tribbles
