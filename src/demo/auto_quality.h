// --quality auto's controller (pure logic, no GL, no clock of its own): fed
// one frame time per frame, it walks a ladder of levels (a preset and a
// render scale, most detailed first) to hold a target frame rate.
//
// The rule (docs/auto.md): frame times are smoothed (an exponential mean;
// the first frame after a change is skipped: it pays the renderer rebuild);
// after a hold (frames and seconds at the level) it steps down when the
// smoothed time is above budget x down_ratio (above budget x far_ratio, as
// many steps as the overshoot is step_cost's power, at least two), and up
// when below budget x up_ratio and the level above is predicted to fit the
// budget (this level's time x the cost ratio of the two, measured on the
// last single step between them; 1.45 until then). A step up that
// the next change undoes still doubles the wait before the next one, so a
// load that sits between two levels settles instead of swinging.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "core/tunable.h"

namespace tribbles {

struct AutoLevel {
    Quality preset;
    float scale; // of the window, 0..1
    // shadow.texels_per_pixel and fur.mesh_error_px at this level; 0: the
    // preset's. Below half scale the map follows the pixels more tightly
    // and the fur's shell meshes are coarser (the constants below).
    float shadow_texels_per_pixel = 0;
    float fur_mesh_error_px = 0;
};

// Auto's levels below half scale: about one map texel per pixel of the
// scene's longer side (a 448 px scene gets a 512 map, not low's 1024), and
// shell meshes whose silhouettes may be 2 of the scene's pixels off (low: 1).
// At 448x252 the fur there is bound by its vertices, not its fragments:
// one thread, 32 -> 22 ms, fur-region SSIM against reference 0.955 -> 0.944.
constexpr float kLowShadowTexelsPerPixel = 1.1f;
constexpr float kLowFurMeshErrorPx = 2.0f;

// The levels from the most detailed down: high at full scale, then the
// render scale and the preset stepped in turn (each step ~30% fewer
// fragments) down to low at min_scale. With a pinned scale only the preset moves.
std::vector<AutoLevel> auto_ladder(float min_scale, std::optional<float> pinned_scale = std::nullopt);

struct AutoRule {
    double down_ratio = 1.1;  // smoothed > budget x this: step down
    double far_ratio = 2.0;   // smoothed > budget x this: several steps down (steps_down)
    double up_ratio = 0.7;    // smoothed < budget x this: step up (a step costs ~1.4x)...
    double fit_ratio = 1.0;   // ...if the level above is predicted below budget x this
    double step_cost = 1.45;  // the cost ratio of two levels until both were measured
    double smoothing = 0.3;   // weight of the newest frame in the mean
    int hold_frames = 3;      // frames measured at a level before it may change
    double hold_s = 0.5;      // seconds at a level before it may step down
    double up_hold_s = 2.0;   // seconds at a level before it may step up
    double max_up_hold_s = 32;
};

class AutoQuality {
public:
    AutoQuality(std::vector<AutoLevel> ladder, double target_fps, AutoRule rule = {});

    // One finished frame: what it cost (ms) and how far the clock moved (s).
    // Values that are not finite and >= 0 are ignored. True when the level changed.
    bool add_frame(double frame_ms, double dt_s);
    void set_target_fps(double fps);

    int level() const { return level_; }
    int level_count() const { return int(ladder_.size()); }
    const AutoLevel& current() const { return ladder_[std::size_t(level_)]; }
    double target_fps() const { return 1000.0 / budget_ms_; }

    struct Report {
        int changes = 0, downs = 0, ups = 0;
        double start_ms = 0;  // smoothed frame time when the first change was decided (or now)
        double final_ms = 0;  // smoothed frame time of the last measured frame
        std::array<double, kQualityCount> seconds_at{}; // clock seconds at each preset
        float min_scale_used = 1;
    };
    const Report& report() const { return report_; }

private:
    void change_to(int level);
    int steps_down() const;            // how many levels the next step down goes
    double step_cost(int above) const; // level `above`'s time over the one below it

    std::vector<AutoLevel> ladder_;
    AutoRule rule_;
    double budget_ms_;
    int level_ = 0;
    int samples_ = -1;       // frames measured at this level; -1: the first is skipped
    double level_s_ = 0;     // clock seconds at this level
    double smoothed_ = 0;
    double up_hold_s_;
    bool last_was_up_ = false;
    std::vector<double> step_cost_; // [i]: level i's time over level i+1's; 0: not measured
    int from_level_ = 0;            // the level before the last change
    double from_ms_ = 0;            // its smoothed time when it was left
    Report report_;
};

} // namespace tribbles
