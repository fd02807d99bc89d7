#include "camera/follow_camera.h"

#include "core/finite.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {
namespace {

float sanitize_dt(double dt) { return std::isfinite(dt) ? float(std::clamp(dt, 0.0, 0.25)) : 0.0f; }

// Frame-rate independent exponential smoothing: the fraction of the way to
// the goal covered in dt, for time constant tau.
float approach(float dt, float tau) { return tau > 0 ? 1.0f - std::exp(-dt / tau) : 1.0f; }

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

} // namespace

const BodyInstance* FollowCamera::find_target(const std::vector<BodyInstance>& bodies) {
    if (bodies.empty()) {
        has_target = false;
        return nullptr;
    }
    // The target itself, else the smallest id above it, else the smallest id.
    const BodyInstance *same = nullptr, *above = nullptr, *lowest = nullptr;
    for (const BodyInstance& b : bodies) {
        if (has_target && b.id == target_id) same = &b;
        if (has_target && b.id > target_id && (!above || b.id < above->id)) above = &b;
        if (!lowest || b.id < lowest->id) lowest = &b;
    }
    const BodyInstance* pick = same ? same : above ? above : lowest;
    has_target = true;
    target_id = pick->id;
    return pick;
}

void FollowCamera::next_target(const std::vector<BodyInstance>& bodies) {
    if (!has_target) {
        find_target(bodies);
        return;
    }
    const BodyInstance *above = nullptr, *lowest = nullptr;
    for (const BodyInstance& b : bodies) {
        if (b.id > target_id && (!above || b.id < above->id)) above = &b;
        if (!lowest || b.id < lowest->id) lowest = &b;
    }
    if (const BodyInstance* pick = above ? above : lowest) target_id = pick->id;
}

void FollowCamera::start(const CameraPose& from, const std::vector<BodyInstance>& bodies, const Room& room) {
    // The tribble nearest the view's centre line (in front of the eye).
    const glm::vec3 forward = pose_forward(from);
    const BodyInstance* best = nullptr;
    float best_cos = -2.0f;
    for (const BodyInstance& b : bodies) {
        const glm::vec3 d = b.position - from.position;
        const float len = glm::length(d);
        const float c = len > 1e-4f ? glm::dot(d, forward) / len : 1.0f;
        if (c > best_cos || (c == best_cos && best && b.id < best->id)) best_cos = c, best = &b;
    }
    has_target = best != nullptr;
    if (best) target_id = best->id;
    yaw_ = from.yaw;
    if (!best) {
        eye = inside(from.position, room);
        look = eye + forward;
        return;
    }
    const glm::vec2 away(from.position.x - best->position.x, from.position.z - best->position.z);
    const float len = glm::length(away);
    behind = len > 1e-3f && std::isfinite(len) ? away / len : glm::vec2(0, 1);
    eye = desired_eye(*best, room);
    look = best->position;
    keep_clear_of(*best, room);
}

glm::vec3 FollowCamera::inside(const glm::vec3& p, const Room& room) const {
    const float hx = std::max(0.0f, room.half_width - wall_margin), hz = std::max(0.0f, room.half_depth - wall_margin);
    const float top = std::max(floor_margin, room.lid_height - wall_margin);
    if (!finite(p)) return {0, std::min(top, 2.0f), 0};
    return {std::clamp(p.x, -hx, hx), std::clamp(p.y, floor_margin, top), std::clamp(p.z, -hz, hz)};
}

glm::vec3 FollowCamera::desired_eye(const BodyInstance& b, const Room& room) const {
    // Near a wall, "behind" may lie beyond it: bend the direction toward the
    // room's middle, more the closer the tribble is (smoothly, so the eye's
    // goal never jumps). Corners push along both axes.
    const auto inward = [&](float p, float half) {
        return -std::copysign(smoothstep(half - 3.0f, half - 0.5f, std::fabs(p)), p);
    };
    glm::vec2 dir = behind + 1.5f * glm::vec2(inward(b.position.x, room.half_width), inward(b.position.z, room.half_depth));
    const float len = glm::length(dir);
    dir = len > 1e-3f ? dir / len : glm::vec2(-behind.y, behind.x); // exactly cancelled: go sideways
    const float r = std::isfinite(b.radius) ? std::clamp(b.radius, 0.0f, 5.0f) : 0.0f;
    const float d = distance + distance_per_radius * r, h = height + height_per_radius * r;
    return inside(b.position + glm::vec3(dir.x * d, h, dir.y * d), room);
}

void FollowCamera::keep_clear_of(const BodyInstance& b, const Room& room) {
    // The tribble may jump at the eye, or the walls squeeze the eye onto it:
    // push the eye out along the line between them, and if the walls stop
    // that, straight up over it.
    const float r = std::isfinite(b.radius) ? std::clamp(b.radius, 0.0f, 5.0f) : 0.0f;
    const float min_distance = r + clearance;
    glm::vec3 d = eye - b.position;
    float len = glm::length(d);
    if (len >= min_distance) return;
    const glm::vec3 dir = len > 1e-4f ? d / len : glm::vec3(0, 1, 0);
    eye = inside(b.position + dir * min_distance, room);
    d = eye - b.position;
    len = glm::length(d);
    if (len >= min_distance) return;
    const float horizontal2 = d.x * d.x + d.z * d.z;
    eye.y = b.position.y + std::sqrt(std::max(0.0f, min_distance * min_distance - horizontal2));
    eye = inside(eye, room);
}

void FollowCamera::update(const std::vector<BodyInstance>& bodies, const Room& room, double dt_seconds) {
    const float dt = sanitize_dt(dt_seconds);
    const BodyInstance* b = find_target(bodies);
    glm::vec3 goal_eye, goal_look;
    if (b && finite(b->position)) {
        const glm::vec2 v(b->velocity_mean.x, b->velocity_mean.z);
        const float speed = glm::length(v);
        if (speed > min_speed && std::isfinite(speed)) {
            // Swing "behind" toward the new heading; a U-turn (the mix
            // cancelling out) turns it sideways first instead of flipping.
            glm::vec2 mixed = behind + (-v / speed - behind) * approach(dt, turn_lag);
            const float len = glm::length(mixed);
            behind = len > 1e-3f ? mixed / len : glm::vec2(-behind.y, behind.x);
        }
        goal_eye = desired_eye(*b, room);
        goal_look = b->position;
    } else {
        // Nobody to follow: an overview of the room from above its +z wall.
        goal_eye = inside(glm::vec3(0, room.wall_height + 2.5f, room.half_depth), room);
        goal_look = glm::vec3(0, 0.5f, 0);
        b = nullptr;
    }
    // Both are inside the interior box, so every per-axis mix is too.
    const float across = approach(dt, eye_lag);
    const glm::vec3 step(across, approach(dt, height_lag), across);
    eye = inside(eye + (goal_eye - eye) * step, room);
    look += (goal_look - look) * approach(dt, look_lag);
    if (!finite(look)) look = goal_look;
    if (b) keep_clear_of(*b, room);
    yaw_ = pose().yaw;
}

CameraPose FollowCamera::pose() const { return look_at_pose(eye, look, yaw_); }

} // namespace tribbles
