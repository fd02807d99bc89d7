// The camera as the demo sees it: the three modes (free fly, flight, follow),
// M cycling them and N picking the next tribble to follow, all driven by one
// InputFrame (core/input.h), so tests run every mode without a window.
// Switching blends instead of jumping: the old mode keeps moving while the
// view crosses over to the new one with a smootherstep weight (no jolt at
// either end), over camera.blend_seconds or longer for a long way; entering
// free fly takes over the current view exactly and coasts on with its
// velocity, decaying. A switch during a blend crosses over from the view of
// that moment.
#pragma once
#include <vector>

#include "camera/camera_mode.h"
#include "camera/flight_camera.h"
#include "camera/follow_camera.h"
#include "camera/free_fly_camera.h"
#include "core/tunable.h"

namespace tribbles {

// What the cameras may look at besides the input.
struct CameraWorld {
    double time = 0;                                   // demo clock in seconds (the flight's)
    const std::vector<BodyInstance>* bodies = nullptr; // the tribbles (follow); null: none
};

// The rig's knob (camera.blend_seconds); the default is every preset's.
struct CameraTunables {
    float blend_seconds = 1.2f; // the shortest crossover of a mode switch, seconds
};
TunableTable<CameraTunables> camera_tunable_table();

class CameraRig {
public:
    CameraRig(const Room& room, CameraMode start_mode);

    // Reads M (next mode), N (next tribble, follow mode), and in free mode
    // W/A/S/D/Q/E, Shift and the mouse.
    void update(const InputFrame& input, const CameraWorld& world, double dt_seconds);
    // Switches now (M does this); a blend starts from the current view.
    void set_mode(CameraMode mode, const CameraWorld& world);

    CameraMode mode() const { return mode_; }
    const CameraPose& pose() const { return pose_; }
    glm::mat4 view_matrix() const { return pose_view_matrix(pose_); }
    bool blending() const { return blending_; }
    // Every mode used, in order (the start mode first): --stats camera.modes_visited.
    // A run that switches more often keeps the first kMaxModesVisited.
    static constexpr std::size_t kMaxModesVisited = 4096;
    const std::vector<CameraMode>& modes_visited() const { return visited_; }

    FreeFlyCamera& free_camera() { return free_; }
    const FlightCamera& flight() const { return flight_; }
    const FollowCamera& follow() const { return follow_; }

    float blend_seconds = CameraTunables{}.blend_seconds; // camera.blend_seconds: the shortest crossing
    // A crossing is stretched so that on average the view moves at most this
    // fast (m/s) and turns at most this fast (rad/s); smootherstep peaks at
    // 1.875 times the average.
    static constexpr float kMaxBlendSpeed = 4.0f, kMaxBlendTurnRate = 1.5f;
    float glide_lag = 0.4f;     // seconds: how fast the coast into free fly dies away

private:
    CameraPose mode_pose(CameraMode m, const CameraWorld& world) const;
    void step_mode(CameraMode m, const FlyControls& controls, const CameraWorld& world, float dt);

    const Room& room_;
    FreeFlyCamera free_;
    FlightCamera flight_;
    FollowCamera follow_;
    CameraMode mode_;
    CameraPose pose_;

    bool started_ = false;
    bool blending_ = false;
    CameraMode from_mode_ = CameraMode::Free;
    bool from_frozen_ = false;  // switched mid-blend: cross over from a still view
    CameraPose from_pose_;      // that view
    float blend_time_ = 0, blend_duration_ = 0;
    float yaw_turn_ = 0;        // signed yaw from the old view to the new, unwrapped
    bool yaw_turn_known_ = false;

    glm::vec3 velocity_{0};     // of the view, per second (free fly inherits it)
    glm::vec3 glide_{0};
    std::vector<CameraMode> visited_;
};

} // namespace tribbles
