// A chase camera behind and above one tribble. "Behind" is the opposite of the
// tribble's mean velocity, swung round slowly after a turn (kept while it sits
// still or only hops). Eye and look-at point are smoothed exponentially, which
// is exact for any frame rate. The eye stays inside the room's interior box,
// a margin clear of every wall: the interior is convex, so no wall ever comes
// between the eye and its tribble. Near a wall the eye swings to the room's
// side; it never enters the tribble. No tribble at all: it eases to an
// overview of the empty room.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "camera/camera_pose.h"
#include "scene/body_instance.h"
#include "scene/room.h"

namespace tribbles {

struct FollowCamera {
    // Framing, in metres: farther and higher for bigger tribbles.
    float distance = 1.0f, distance_per_radius = 3.0f; // horizontal, behind
    float height = 0.4f, height_per_radius = 1.5f;     // above the centre
    float clearance = 0.35f;   // eye to the tribble's surface, at least
    float wall_margin = 0.3f;  // eye to any wall, at least (6x the near plane)
    float floor_margin = 0.3f; // eye above the floor, at least
    // Smoothing time constants, in seconds. The eye rises and falls slower
    // than it moves across, so a hopping tribble does not bob the view.
    float eye_lag = 0.35f, height_lag = 0.8f, look_lag = 0.12f, turn_lag = 0.9f;
    float min_speed = 0.3f;    // m/s: slower than this a tribble has no "behind"

    // State.
    bool has_target = false;
    std::uint32_t target_id = 0;
    glm::vec3 eye{0, 3, 5}, look{0};
    glm::vec2 behind{0, 1}; // unit xz direction from the tribble toward the eye

    // Takes over from another camera at `from`: follows the tribble nearest
    // the middle of that view, starting on the side the view came from.
    void start(const CameraPose& from, const std::vector<BodyInstance>& bodies, const Room& room);
    // The tribble with the next larger id (wrapping round); with one tribble
    // it stays on that one.
    void next_target(const std::vector<BodyInstance>& bodies);
    void update(const std::vector<BodyInstance>& bodies, const Room& room, double dt_seconds);
    CameraPose pose() const;

    // The followed tribble in `bodies`; when it is gone, the one with the next
    // id becomes the target. nullptr when there are no tribbles.
    const BodyInstance* find_target(const std::vector<BodyInstance>& bodies);

private:
    glm::vec3 desired_eye(const BodyInstance& b, const Room& room) const;
    glm::vec3 inside(const glm::vec3& p, const Room& room) const; // clamp into the interior
    void keep_clear_of(const BodyInstance& b, const Room& room);
    float yaw_ = 0; // last pose's yaw: kept when looking straight down
};

} // namespace tribbles
