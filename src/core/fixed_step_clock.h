// Fixed-rate simulation clock (Glenn Fiedler's "Fix your timestep"): frame
// time is accumulated and spent in whole steps of `step` seconds; what is left
// over becomes the interpolation factor for rendering. Catch-up after a stall
// is capped so one slow frame never turns into a spiral of ever longer frames.
#pragma once
#include <cstdint>

namespace tribbles {

class FixedStepClock {
public:
    // step_hz: simulation rate; max_steps_per_frame: catch-up cap. Time beyond
    // the cap is dropped (and counted), never simulated in one giant step.
    FixedStepClock(double step_hz, int max_steps_per_frame);

    // Adds one frame's elapsed time; returns how many steps to simulate now.
    // Negative, NaN or infinite frame times count as zero (and infinite ones
    // as a stall: the cap applies).
    int advance(double frame_seconds);

    double step_seconds() const { return step_; }
    // Fraction of a step between the last simulated state and the next, [0,1).
    double alpha() const { return accumulator_ / step_; }
    // Simulated time, derived from the step count so it never drifts.
    double sim_time() const { return double(steps_) * step_; }
    std::uint64_t steps() const { return steps_; }
    double dropped_seconds() const { return dropped_; }
    int max_steps_per_frame() const { return max_steps_; }

private:
    double step_;
    int max_steps_;
    double accumulator_ = 0.0;
    std::uint64_t steps_ = 0;
    double dropped_ = 0.0;
};

// Headless runs use a virtual clock: frame i happens at exactly i / fps, so
// two runs see the same times to the bit.
inline double virtual_frame_time(std::uint64_t frame, double fps) { return double(frame) / fps; }

} // namespace tribbles
