// The demo as a whole: init wires the subsystems, run() is the frame loop
// (docs/design.md), shutdown happens in reverse order when App goes away.
#pragma once
#include "demo/options.h"
#include "core/data_paths.h"
#include "demo/tunables.h"

namespace tribbles {

// Runs the demo (windowed or headless) to its end; returns the exit status.
int run_demo(const Options& options, const Settings& settings, const DataPaths& paths);

} // namespace tribbles
