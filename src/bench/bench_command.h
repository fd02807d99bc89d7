// `tribbles --bench [--out DIR] [--size WxH] [--frames N]`: the render bench
// (render_bench.h), then the physics and music benchmarks of their issues
// (bench.physics / bench.music switch them off), printed as tables and
// written to DIR/bench.json and DIR/bench.png.
#pragma once
#include "demo/options.h"
#include "demo/tunables.h"
#include "core/data_paths.h"

namespace tribbles {

constexpr int kBenchWidth = 640, kBenchHeight = 360, kBenchFrames = 120;

// The exit status: 0, 1 for a runtime failure (one line on stderr).
int run_bench_command(const Options& options, const Settings& settings, const DataPaths& paths);

} // namespace tribbles
