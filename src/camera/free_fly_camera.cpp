#include "camera/free_fly_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {

FlyControls fly_controls_from_input(const InputFrame& in) {
    FlyControls c;
    c.move.x = float(in.is_held(Key::D)) - float(in.is_held(Key::A));
    c.move.y = float(in.is_held(Key::Q)) - float(in.is_held(Key::E));
    c.move.z = float(in.is_held(Key::W)) - float(in.is_held(Key::S));
    c.look = glm::vec2(float(in.mouse_dx), float(in.mouse_dy));
    c.fast = in.is_held(Key::Shift);
    return c;
}

static float finite_or_zero(float v) { return std::isfinite(v) ? v : 0.0f; }

void FreeFlyCamera::update(const FlyControls& c, double dt_seconds) {
    // A stall must not fling the camera across the room; a bogus time not at all.
    const float dt = std::isfinite(dt_seconds) ? float(std::clamp(dt_seconds, 0.0, 0.25)) : 0.0f;
    yaw += finite_or_zero(c.look.x) * radians_per_pixel;
    pitch -= finite_or_zero(c.look.y) * radians_per_pixel;
    pitch = std::clamp(pitch, -kMaxPitch, kMaxPitch);
    yaw = std::remainder(yaw, 2.0f * float(M_PI)); // stays small after hours of turning

    glm::vec3 move(finite_or_zero(c.move.x), finite_or_zero(c.move.y), finite_or_zero(c.move.z));
    move = glm::clamp(move, glm::vec3(-1), glm::vec3(1));
    if (glm::dot(move, move) > 1.0f) move = glm::normalize(move); // diagonals are not faster
    const float v = speed * (c.fast ? fast_multiplier : 1.0f) * dt;
    position += (right() * move.x + glm::vec3(0, 1, 0) * move.y + forward() * move.z) * v;
}

glm::vec3 FreeFlyCamera::forward() const { return pose_forward(pose()); }
glm::vec3 FreeFlyCamera::right() const { return pose_right(pose()); }
glm::mat4 FreeFlyCamera::view_matrix() const { return pose_view_matrix(pose()); }

void FreeFlyCamera::set_pose(const CameraPose& p) {
    const bool finite = std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z);
    if (finite) position = p.position;
    yaw = wrap_angle(p.yaw);
    pitch = std::isfinite(p.pitch) ? std::clamp(p.pitch, -kMaxPitch, kMaxPitch) : 0.0f;
}

} // namespace tribbles
