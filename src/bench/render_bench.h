// The rendering half of `tribbles --bench`: every row of bench_rows.h gets
// its own tunables and Renderer in one OSMesa context, and all of them draw
// the same frames of one DemoWorld (the camera flight, the music's beat on
// the demo clock, physics, the travelling light). The frames are spread
// evenly over one whole flight loop, so the path passes near and far
// tribbles, and at every frame the rows take turns in a rotating order, so
// the machine's noise falls on all of them alike. Each frame is timed as
// draw + glFinish on the CPU (GPU time too where timer queries work), and
// compared with the reference row's image of the same frame (PSNR, SSIM)
// on up to bench.scored_frames of the frames.
// Also measured: the fill rate (bench/fill_rate.h) before and after the
// frames, where each preset's time goes pass by pass, and what the shadow
// cache saves on a still frame (in the flight the light always moves).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bench_rows.h"
#include "bench/fill_rate.h"
#include "bench/region_error.h"
#include "core/summary_stats.h"
#include "platform/platform.h"
#include "render/pass_times.h"

namespace tribbles {

struct RenderBenchDesc {
    int width = 640, height = 360;
    int frames = 120;                      // spread over one flight loop
    // At most this many frames, evenly spread, are scored: the reference
    // draws only on them (at 720p it costs as much as all the other rows
    // together), and so do the rows marked `scored_frames_only`; every other
    // row is timed on every frame.
    int scored_frames = BenchTunables{}.scored_frames;
    std::uint64_t seed = 1;
    int tribbles = 24;
    std::string music_path;                // beat source; empty: silent
    std::vector<std::string> assignments;  // the user's --set, for every row
    std::string shader_dir;
    // Where the frames of the perceptual rows are saved and scored with
    // butteraugli (bench/perceptual.h); empty: no perceptual score.
    std::string frames_dir;
    HeadlessApi headless_api = HeadlessApi::OsMesa; // --headless=egl: a GPU where there is one
    void (*progress)(int frame, int frames) = nullptr;
};

struct RowResult {
    BenchRowSpec spec;
    std::vector<std::pair<std::string, double>> changed; // the knobs it changes from its preset
    std::vector<double> ms, gpu_ms, fragments; // one per frame
    double draw_calls = 0, shells = 0;     // per frame, mean
    Summary ms_summary;
    double gpu_ms_median = -1, gpu_ms_p95 = -1; // -1: no usable timer queries
    double fragments_mean = 0;
    ErrorSeries error;                     // against the reference, per frame
    ErrorSummary err;                      // ... and over the frames
    // butteraugli over the saved frames (perceptual rows only); frames 0: not scored.
    int butteraugli_frames = 0;
    double butteraugli_max = 0, butteraugli_mean = 0;
    // The preset rows' pass split: medians of a twin timed pass by pass
    // with the overlay shown (the glFinish between passes stays out of ms).
    bool has_passes = false;
    PassTimes passes;
};

// The rows whose frames are saved and scored with butteraugli: the presets,
// and `high, no fur` (a score that must see the missing fur).
bool perceptual_row(const BenchRowSpec& spec);
// butteraugli looks at about this many frames of the run (the tool takes
// seconds a pair at 640x360).
constexpr int kPerceptualFrames = 12;

struct ShadowCacheResult {
    double ms_on = 0, ms_off = 0;   // median, the same frame drawn again and again
    std::uint64_t renders_on = 0;   // shadow-map renders with the cache on
    int frames = 0;
};

// The kept walls (shadow.static_cache) under a still light and camera
// while the tribbles move (the full cache cannot hit there).
struct StaticCacheResult {
    double ms_on = 0, ms_off = 0;               // median frame, passes timed
    double shadow_ms_on = 0, shadow_ms_off = 0; // median shadow pass
    std::uint64_t kept = 0, renders = 0;
    int frames = 0;
};

struct RenderBenchResult {
    std::string renderer;           // GL_RENDERER
    int width = 0, height = 0, frames = 0;
    int scored_frames = 0;          // of the frames, those scored against the reference
    double flight_seconds = 0;
    std::vector<RowResult> rows;    // rows[0] is the reference
    FillRate fill_rate;             // measured before and after the frames
    PassTimes high_passes;          // medians, with the overlay shown
    PassTimes high_passes_gpu;      // GPU medians of the high row (timestamps), where timed
    bool gpu_timed = false;         // timer queries trusted (gfx/timer_trust.h)
    std::string gpu_reason;         // why not
    ShadowCacheResult shadow_cache;
    StaticCacheResult static_cache;
};

bool run_render_bench(const RenderBenchDesc& desc, RenderBenchResult* out, std::string* error);

} // namespace tribbles
