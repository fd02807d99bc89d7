// What the physics did over a run, for the --stats "physics" section and the
// tests: counts and extremes gathered in the step path without allocating.
#pragma once
#include <cstdint>

#include "core/json_writer.h"
#include "physics/log_histogram.h"

namespace tribbles {

struct PhysicsStats {
    std::uint64_t steps = 0;
    LogHistogram step_ms;            // wall time of each whole step (Bullet and bookkeeping)
    std::uint64_t nan_count = 0;     // body states with a non-finite position, velocity or orientation
    std::uint64_t escaped = 0;       // bodies found outside the room (each counted once)
    double max_penetration = 0;      // metres: deepest contact any narrowphase reported
    double max_speed = 0;            // m/s: fastest dynamic tribble
    std::uint64_t jumps = 0;
    double awake_sum = 0;            // sum over steps of the fraction of tribbles awake
    std::uint64_t ccd_bodies = 0;    // body-steps moving fast enough for a swept test
    std::uint64_t projections = 0;   // overlaps pushed out after a step (deeper than the slop)

    // Members of the "physics" object (the caller opens and closes it).
    void write(JsonWriter& j) const;
};

} // namespace tribbles
