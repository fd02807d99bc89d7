#include "camera/camera_pose.h"

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "camera/camera_mode.h"

namespace tribbles {

const char* camera_mode_name(CameraMode m) {
    switch (m) {
    case CameraMode::Free: return "free";
    case CameraMode::Flight: return "flight";
    case CameraMode::Follow: return "follow";
    }
    return "free";
}

glm::vec3 pose_forward(const CameraPose& p) {
    return {std::cos(p.pitch) * std::sin(p.yaw), std::sin(p.pitch), -std::cos(p.pitch) * std::cos(p.yaw)};
}

glm::vec3 pose_right(const CameraPose& p) { return {std::cos(p.yaw), 0.0f, std::sin(p.yaw)}; }

glm::mat4 pose_view_matrix(const CameraPose& p) {
    return glm::lookAt(p.position, p.position + pose_forward(p), glm::vec3(0, 1, 0));
}

CameraPose look_at_pose(const glm::vec3& eye, const glm::vec3& target, float fallback_yaw) {
    CameraPose pose;
    pose.position = eye;
    const glm::vec3 d = target - eye;
    const float horizontal = std::sqrt(d.x * d.x + d.z * d.z);
    pose.yaw = horizontal > 1e-6f ? std::atan2(d.x, -d.z) : fallback_yaw;
    pose.pitch = std::clamp(std::atan2(d.y, horizontal), -kMaxPitch, kMaxPitch);
    if (!std::isfinite(pose.yaw)) pose.yaw = 0;
    if (!std::isfinite(pose.pitch)) pose.pitch = 0;
    return pose;
}

float wrap_angle(float radians) {
    if (!std::isfinite(radians)) return 0;
    return std::remainder(radians, 2.0f * float(M_PI));
}

float smootherstep(float x) {
    x = std::clamp(x, 0.0f, 1.0f);
    return x * x * x * (x * (x * 6 - 15) + 10);
}

CameraPose blend_poses(const CameraPose& a, const CameraPose& b, float w, float yaw_turn) {
    CameraPose p;
    p.position = a.position + (b.position - a.position) * w;
    p.yaw = wrap_angle(a.yaw + yaw_turn * w);
    p.pitch = a.pitch + (b.pitch - a.pitch) * w;
    return p;
}

} // namespace tribbles
