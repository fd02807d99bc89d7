#include "camera/camera_rig.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {
namespace {

const std::vector<BodyInstance> kNoBodies;

const std::vector<BodyInstance>& bodies_of(const CameraWorld& w) { return w.bodies ? *w.bodies : kNoBodies; }

} // namespace

CameraRig::CameraRig(const Room& room, CameraMode start_mode) : room_(room), flight_(room), mode_(start_mode) {
    visited_.push_back(start_mode);
    pose_ = free_.pose();
}

void CameraRig::set_mode(CameraMode mode, const CameraWorld& world) {
    if (mode == mode_) return;
    if (mode == CameraMode::Free) {
        // Free fly starts exactly where the view is and coasts on.
        free_.set_pose(pose_);
        glide_ = velocity_;
        blending_ = false;
    } else {
        if (mode == CameraMode::Follow) follow_.start(pose_, bodies_of(world), room_);
        from_frozen_ = blending_; // mid-blend: the old view is itself a mix
        from_pose_ = pose_;
        from_mode_ = mode_;
        blending_ = true;
        blend_time_ = 0;
        yaw_turn_known_ = false;
    }
    mode_ = mode;
    if (visited_.size() < kMaxModesVisited) visited_.push_back(mode);
}

void CameraRig::step_mode(CameraMode m, const FlyControls& controls, const CameraWorld& world, float dt) {
    switch (m) {
    case CameraMode::Free:
        free_.update(controls, dt);
        if (glide_ != glm::vec3(0)) {
            free_.position += glide_ * dt;
            glide_ *= std::exp(-dt / glide_lag);
            if (glm::dot(glide_, glide_) < 1e-8f || !std::isfinite(glide_.x + glide_.y + glide_.z)) glide_ = glm::vec3(0);
        }
        break;
    case CameraMode::Flight: break; // a pure function of the clock
    case CameraMode::Follow: follow_.update(bodies_of(world), room_, dt); break;
    }
}

CameraPose CameraRig::mode_pose(CameraMode m, const CameraWorld& world) const {
    switch (m) {
    case CameraMode::Free: return free_.pose();
    case CameraMode::Flight: return flight_.pose_at(world.time);
    case CameraMode::Follow: return follow_.pose();
    }
    return free_.pose();
}

void CameraRig::update(const InputFrame& input, const CameraWorld& world, double dt_seconds) {
    const float dt = std::isfinite(dt_seconds) ? float(std::clamp(dt_seconds, 0.0, 0.25)) : 0.0f;
    if (!started_) { // the first frame: the start mode meets the world
        started_ = true;
        if (mode_ == CameraMode::Follow) follow_.start(free_.pose(), bodies_of(world), room_);
        if (mode_ == CameraMode::Follow) follow_.update(bodies_of(world), room_, 0);
    }
    for (Key k : input.pressed)
        if (k == Key::M) set_mode(next_camera_mode(mode_), world);
    if (mode_ == CameraMode::Follow && input.was_pressed(Key::N)) follow_.next_target(bodies_of(world));

    step_mode(mode_, fly_controls_from_input(input), world, dt);
    if (blending_ && !from_frozen_) step_mode(from_mode_, FlyControls{}, world, dt);

    CameraPose next = mode_pose(mode_, world);
    if (blending_) {
        const CameraPose from = from_frozen_ ? from_pose_ : mode_pose(from_mode_, world);
        // The yaw turn is chosen on the blend's first frame and then followed
        // continuously, so it never flips to the other way round mid-blend.
        const float turn = wrap_angle(next.yaw - from.yaw);
        if (!yaw_turn_known_) {
            // Long crossings take longer, so the view never rushes: on
            // average at most kMaxBlendSpeed and kMaxBlendTurnRate.
            const float far = glm::distance(from.position, next.position) / kMaxBlendSpeed;
            const float round = std::max(std::fabs(turn), std::fabs(next.pitch - from.pitch)) / kMaxBlendTurnRate;
            blend_duration_ = blend_seconds > 0 ? std::max({blend_seconds, far, round}) : 0.0f;
            yaw_turn_ = turn;
            yaw_turn_known_ = true;
        }
        yaw_turn_ += wrap_angle(turn - yaw_turn_);
        blend_time_ += dt;
        const float w = blend_duration_ > 0 ? smootherstep(blend_time_ / blend_duration_) : 1.0f;
        if (w < 1.0f) next = blend_poses(from, next, w, yaw_turn_);
        else blending_ = false; // exactly the new mode from here on
    }
    if (dt > 0) velocity_ = (next.position - pose_.position) / dt;
    pose_ = next;
}


TunableTable<CameraTunables> camera_tunable_table() {
    return {
        {&CameraTunables::blend_seconds, "camera.blend_seconds", 0, 5, {1.2, 1.2, 1.2},
         "shortest crossover of a camera mode switch, seconds (long ways take longer; 0: a cut)"},
    };
}

} // namespace tribbles
