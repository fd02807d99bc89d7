#include "demo/auto_quality.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

std::vector<AutoLevel> auto_ladder(float min_scale, std::optional<float> pinned_scale) {
    std::vector<float> scales;
    if (pinned_scale) {
        scales = {*pinned_scale};
    } else {
        min_scale = std::clamp(min_scale, 0.05f, 1.0f);
        for (float s : {1.0f, 0.85f, 0.7f, 0.6f, 0.5f, 0.42f})
            if (s > min_scale + 1e-3f) scales.push_back(s);
        scales.push_back(min_scale);
    }
    const Quality presets[] = {Quality::High, Quality::Medium, Quality::Low};
    const int last_preset = 2, last_scale = int(scales.size()) - 1;
    std::vector<AutoLevel> ladder;
    int p = 0, s = 0;
    ladder.push_back({presets[p], scales[std::size_t(s)]});
    while (p < last_preset || s < last_scale) {
        // Scale first, then preset, in turn (the scale leads by at most one step).
        if (p == last_preset || (s <= p && s < last_scale)) ++s;
        else ++p;
        ladder.push_back({presets[p], scales[std::size_t(s)]});
    }
    for (AutoLevel& l : ladder)
        if (l.scale < 0.5f - 1e-3f) {
            l.shadow_texels_per_pixel = kLowShadowTexelsPerPixel;
            l.fur_mesh_error_px = kLowFurMeshErrorPx;
        }
    return ladder;
}

AutoQuality::AutoQuality(std::vector<AutoLevel> ladder, double target_fps, AutoRule rule)
    : ladder_(std::move(ladder)), rule_(rule), budget_ms_(0), up_hold_s_(rule.up_hold_s) {
    if (ladder_.empty()) ladder_.push_back({Quality::High, 1.0f});
    step_cost_.assign(ladder_.size(), 0.0);
    set_target_fps(target_fps);
    report_.min_scale_used = current().scale;
}

void AutoQuality::set_target_fps(double fps) {
    budget_ms_ = 1000.0 / std::clamp(std::isfinite(fps) ? fps : 30.0, 1.0, 1000.0);
}

bool AutoQuality::add_frame(double frame_ms, double dt_s) {
    if (!std::isfinite(frame_ms) || frame_ms < 0 || !std::isfinite(dt_s) || dt_s < 0) return false;
    report_.seconds_at[std::size_t(current().preset)] += dt_s;
    level_s_ += dt_s;
    if (samples_++ < 0) return false; // the frame that paid for the change
    smoothed_ = samples_ == 1 ? frame_ms : smoothed_ + rule_.smoothing * (frame_ms - smoothed_);
    report_.final_ms = smoothed_;
    if (report_.changes == 0) report_.start_ms = smoothed_;
    if (samples_ < rule_.hold_frames) return false;
    if (samples_ == rule_.hold_frames && std::abs(from_level_ - level_) == 1) { // a single step, just measured
        const double upper = from_level_ < level_ ? from_ms_ : smoothed_, lower = from_level_ < level_ ? smoothed_ : from_ms_;
        if (lower > 0) step_cost_[std::size_t(std::min(from_level_, level_))] = std::clamp(upper / lower, 1.0, 4.0);
    }

    const int last = level_count() - 1;
    if (smoothed_ > budget_ms_ * rule_.down_ratio && level_ < last && level_s_ >= rule_.hold_s) {
        // An up undone at once: wait longer before the next one.
        if (last_was_up_) up_hold_s_ = std::min(up_hold_s_ * 2, rule_.max_up_hold_s);
        last_was_up_ = false;
        ++report_.downs;
        change_to(std::min(last, level_ + steps_down()));
        return true;
    }
    if (smoothed_ < budget_ms_ * rule_.up_ratio && level_ > 0 && level_s_ >= up_hold_s_ &&
        smoothed_ * step_cost(level_ - 1) < budget_ms_ * rule_.fit_ratio) {
        // The last up held: the wait shrinks back towards the rule's.
        if (last_was_up_) up_hold_s_ = std::max(up_hold_s_ * 0.5, rule_.up_hold_s);
        last_was_up_ = true;
        ++report_.ups;
        change_to(level_ - 1);
        return true;
    }
    return false;
}

// Far over budget, as many steps as it takes to come down to it at
// rule_.step_cost each (at least 2): a 400 ms frame at a 33 ms budget goes
// 7 levels at once instead of paying a hold at each. The steps at the bottom
// save less than that (costs that do not scale), so this stops short.
int AutoQuality::steps_down() const {
    const double over = smoothed_ / budget_ms_;
    if (over <= rule_.far_ratio) return 1;
    return std::max(2, int(std::lround(std::log(over) / std::log(std::max(rule_.step_cost, 1.01)))));
}

double AutoQuality::step_cost(int above) const {
    const double measured = step_cost_[std::size_t(above)];
    return measured > 0 ? measured : rule_.step_cost;
}

void AutoQuality::change_to(int level) {
    from_level_ = level_;
    from_ms_ = smoothed_;
    level_ = level;
    samples_ = -1;
    level_s_ = 0;
    ++report_.changes;
    report_.min_scale_used = std::min(report_.min_scale_used, current().scale);
}

} // namespace tribbles
