// A free-flying first-person camera: yaw and pitch only (it can never roll),
// pitch clamped short of straight up/down so the view basis never degenerates,
// movement scaled by elapsed time so speed does not depend on frame rate.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "camera/camera_pose.h"
#include "core/input.h"

namespace tribbles {

// What the user asks the camera to do this frame, independent of devices.
struct FlyControls {
    glm::vec3 move{0};  // x right, y up, z forward; each -1..1
    glm::vec2 look{0};  // mouse movement in pixels (x right, y down)
    bool fast = false;
};

// W/A/S/D, Q up, E down, Shift faster, mouse look.
FlyControls fly_controls_from_input(const InputFrame& input);

struct FreeFlyCamera {
    glm::vec3 position{0.0f, 2.4f, 5.6f}; // inside the room, above the +z wall
    float yaw = 0.0f;     // radians, 0 looks along -z, positive turns right
    float pitch = -0.3f;  // radians, positive looks up

    float speed = 3.0f;              // metres per second
    float fast_multiplier = 4.0f;    // with Shift held
    float radians_per_pixel = 0.0025f;
    static constexpr float kMaxPitch = tribbles::kMaxPitch; // ~87.7 degrees

    void update(const FlyControls& controls, double dt_seconds);
    glm::vec3 forward() const;
    glm::vec3 right() const;
    glm::mat4 view_matrix() const;

    CameraPose pose() const { return {position, yaw, pitch}; }
    // Takes over another camera's view (switching modes): no jump.
    void set_pose(const CameraPose& p);
};

} // namespace tribbles
