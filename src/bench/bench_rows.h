// The configurations `tribbles --bench` renders: the reference, the three
// presets users get from --quality, the 2007-style naive baseline, sweeps of
// the knobs the effect issues tuned (shells, shadow size and filter), and one
// row per saving the renderer makes, each the `high` preset with that one
// saving switched off, so its cost and its error are a ratio of two rows.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "demo/tunables.h"

namespace tribbles {

enum class RowGroup { Reference, Preset, Baseline, Sweep, Saving };
const char* row_group_name(RowGroup g);

struct BenchRowSpec {
    std::string name;
    RowGroup group;
    Quality quality;                          // the preset it starts from
    std::function<void(Tunables&)> change;    // then this (none: the preset as it is)
    std::string what;                         // one line for the table
    // Drawn on the scored frames only (bench/render_bench.h): the rows that
    // cost like the reference and are there for their error.
    bool scored_frames_only = false;
};

std::vector<BenchRowSpec> bench_row_specs();

// The row's tunables: the user's --set assignments over the row's preset,
// then the row's own change. *preset gets them before that change.
bool row_tunables(const BenchRowSpec& row, const std::vector<std::string>& assignments, Tunables* out,
                  std::string* error, Tunables* preset = nullptr);

// The knobs whose values differ between two sets of tunables, name by name
// (what a row changes from its preset, for bench.json).
std::vector<std::pair<std::string, double>> tunable_differences(const Tunables& from, const Tunables& to);

} // namespace tribbles
