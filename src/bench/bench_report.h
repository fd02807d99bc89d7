// What `tribbles --bench` prints and writes from a finished render bench:
// the table (stdout and README), the "rows" of bench.json with each row's
// per-frame error, and bench.png (ms against mean SSIM, fur region and frame).
#pragma once
#include <string>
#include <vector>

#include "bench/plot.h"
#include "bench/render_bench.h"
#include "core/json_writer.h"

namespace tribbles {

std::string render_bench_table(const RenderBenchResult& r);
// Members "render" (machine, size, frames, passes, shadow cache) and "rows".
void write_render_bench(JsonWriter& j, const RenderBenchResult& r);
// fur_region: y is the fur-region SSIM, else the whole frame's.
std::vector<PlotPoint> render_bench_points(const RenderBenchResult& r, bool fur_region);
// bench.png: two panels, fur-region SSIM against time above, the whole
// frame's below.
Image render_bench_plot(const RenderBenchResult& r, const std::string& title);

} // namespace tribbles
