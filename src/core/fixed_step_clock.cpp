#include "core/fixed_step_clock.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

FixedStepClock::FixedStepClock(double step_hz, int max_steps_per_frame)
    : step_(1.0 / step_hz), max_steps_(std::max(1, max_steps_per_frame)) {}

int FixedStepClock::advance(double frame_seconds) {
    if (std::isnan(frame_seconds) || frame_seconds < 0.0) frame_seconds = 0.0;
    const double budget = step_ * max_steps_;
    if (!(frame_seconds <= budget)) { // also catches +inf
        dropped_ += std::isinf(frame_seconds) ? 0.0 : frame_seconds - budget;
        frame_seconds = budget;
    }
    accumulator_ += frame_seconds;
    // A relative epsilon keeps an exact multiple (1/60 s frames, 1/120 s steps)
    // from losing a step to rounding.
    const double epsilon = step_ * 1e-9;
    int steps = 0;
    while (accumulator_ + epsilon >= step_ && steps < max_steps_) {
        accumulator_ -= step_;
        ++steps;
    }
    if (steps == max_steps_ && accumulator_ >= step_) { // leftover beyond the cap
        dropped_ += accumulator_ - std::fmod(accumulator_, step_);
        accumulator_ = std::fmod(accumulator_, step_);
    }
    accumulator_ = std::max(0.0, accumulator_);
    steps_ += std::uint64_t(steps);
    return steps;
}

} // namespace tribbles
