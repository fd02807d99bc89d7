// The configurations `tribbles --bench` renders: the reference, the three
// presets users get from --quality, the 2007-style naive baseline, sweeps of
// the knobs the effect issues tuned (shells, shadow size and filter), and one
// row per saving the renderer makes, each the `high` preset with that one
// saving switched off, so its cost and its error are a ratio of two rows.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/settings.h"

namespace tribbles {

enum class RowGroup { Reference, Preset, Baseline, Sweep, Saving };
const char* row_group_name(RowGroup g);

struct BenchRowSpec {
    std::string name;
    RowGroup group;
    Quality quality;                                   // the preset it starts from
    std::vector<std::pair<std::string, double>> set;   // then these tunables
    std::string what;                                  // one line for the table
};

std::vector<BenchRowSpec> bench_row_specs();

// The row's settings: tunables at their defaults, the user's --set
// assignments, the row's preset, then the row's own values.
bool row_settings(const BenchRowSpec& row, const std::vector<std::string>& assignments, Settings* out,
                  std::string* error);

} // namespace tribbles
