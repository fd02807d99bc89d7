// What `tribbles --bench` prints and writes from a finished render bench:
// the table (stdout and README), the "rows" of bench.json with each row's
// per-frame error, and the points of bench.png (ms against mean SSIM).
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
std::vector<PlotPoint> render_bench_points(const RenderBenchResult& r);

} // namespace tribbles
