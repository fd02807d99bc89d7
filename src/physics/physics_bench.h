// The physics benchmark (bench.json's "physics"): step cost against tribble count (with and
// without sleeping, so the saving is a ratio from one run), and error against
// time step: 60/120/240 Hz against a 1000 Hz reference on the same thrown
// crowd (penetration depth, resting jitter, energy curve), plus 120 Hz with
// the post-step overlap projection off, to show what it buys. A library
// function, so `tribbles --bench` can put it into bench.json's "physics";
// tribbles-physics-bench prints it. One build is float or double: run both
// builds' benchmarks to compare precisions.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_writer.h"

namespace tribbles {

struct PhysicsBenchOptions {
    std::vector<int> counts{16, 64, 256, 1024};
    double warmup_s = 2.0;   // simulated seconds before step times count (the drop and first jumps)
    double measure_s = 4.0;  // simulated seconds of timed steps per count
    std::vector<double> rates{60, 120, 240};
    double reference_hz = 1000;
    int error_tribbles = 64;
    double settle_s = 6.0;   // thrown at 0.2 s, settled (sleeping off) by then
    double jitter_s = 2.0;   // resting window after settle_s
    std::uint64_t seed = 1;
};

struct StepCostRow {
    int tribbles = 0;
    double ms_median = 0, ms_p95 = 0;
    double us_per_tribble = 0;   // median / tribbles
    double awake_fraction = 0;   // of tribbles, mean over the timed steps
    double ms_median_no_sleep = 0;
};

struct TimeStepRow {
    double hz = 0;
    bool projection = true;         // false: the post-step overlap projection switched off
    double max_penetration_mm = 0;  // deepest contact over the run
    double rest_penetration_mm = 0; // mean deepest contact over the resting window
    double jitter_mm_s = 0;         // RMS speed of resting tribbles
    double energy_error = 0;        // max |E - E_ref| over the run / energy the throw added
    double energy_drift = 0;        // mean (E - E_ref) / energy added: > 0 keeps too much
    double ms_per_sim_second = 0;
    int nan_count = 0, escaped = 0;
};

struct PhysicsBenchResult {
    std::string precision;
    double reference_hz = 0;
    int error_tribbles = 0;
    std::vector<StepCostRow> cost;
    std::vector<TimeStepRow> accuracy; // the rates, 120 Hz without projection, then the reference itself
};

// progress (optional) gets one line per finished row.
PhysicsBenchResult run_physics_bench(const PhysicsBenchOptions& options, void (*progress)(const char*) = nullptr);
std::string format_physics_bench(const PhysicsBenchResult& result);
// Members of the "physics" object (the caller opens and closes it).
void write_physics_bench(JsonWriter& j, const PhysicsBenchResult& result);

} // namespace tribbles
