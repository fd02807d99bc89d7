#include "bench/render_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "demo/demo_world.h"
#include "core/image_compare.h"
#include "core/ssim.h"
#include "platform/platform.h"
#include "render/renderer.h"

namespace tribbles {
namespace {

// One renderer drawing the shared frames with its own settings.
struct Contestant {
    Tunables tunables, preset;                  // the row's, and its preset's
    Renderer renderer;
    Image image;
    bool overlay = false;                       // shows the overlay (pass timing only)
    std::vector<double> ms, gpu_ms, fragments;
    std::vector<PassTimes> passes, gpu_passes;
    double draw_calls = 0, shells = 0;
};

bool make_contestant(const BenchRowSpec& spec, const RenderBenchDesc& desc, const Room& room, bool overlay,
                     Contestant* c, std::string* error) {
    if (!row_tunables(spec, desc.assignments, &c->tunables, error, &c->preset)) return false;
    RendererDesc rd = renderer_desc(c->tunables, desc.shader_dir, room);
    rd.wait_for_counters = true;
    rd.overlay = overlay;
    c->overlay = overlay;
    if (!c->renderer.init(rd, error)) {
        *error = spec.name + ": " + *error;
        return false;
    }
    return true;
}

// Draws one frame and times it; the image is read back when wanted.
void draw_timed(Contestant& c, FrameView& view, Platform& platform, bool read_back) {
    view.overlay.visible = c.overlay;
    RenderCounters counters;
    const auto t0 = std::chrono::steady_clock::now();
    c.renderer.draw(view, &counters);
    glFinish();
    c.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    view.overlay.visible = false;
    const gl::GpuFrameResult gpu = c.renderer.collect_counters();
    if (gpu.valid) {
        c.fragments.push_back(gpu.fragments);
        if (gpu.timed) c.gpu_ms.push_back(gpu.gpu_ms);
        if (gpu.timed) c.gpu_passes.push_back(gpu_pass_times(gpu));
    }
    c.draw_calls += counters.draw_calls;
    c.shells += counters.shells_drawn;
    c.passes.push_back(c.renderer.pass_times());
    if (read_back) platform.read_pixels(&c.image);
}

double mean_of(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / double(v.size());
}

PassTimes median_passes(const std::vector<PassTimes>& p) {
    const auto median = [&](double PassTimes::*field) {
        std::vector<double> v;
        for (const PassTimes& t : p) v.push_back(t.*field);
        return summarize(v).median;
    };
    return {median(&PassTimes::shadow_ms), median(&PassTimes::opaque_ms), median(&PassTimes::fur_ms),
            median(&PassTimes::overlay_ms)};
}

// The row's result: its timings and counts, and its errors against the
// reference frame by frame.
RowResult finish_row(const BenchRowSpec& spec, const Contestant& c, const std::vector<double>& psnr,
                     const std::vector<double>& ssim, int frames) {
    RowResult r;
    r.spec = spec;
    r.changed = tunable_differences(c.preset, c.tunables);
    r.ms = c.ms;
    r.gpu_ms = c.gpu_ms;
    r.fragments = c.fragments;
    r.ms_summary = summarize(c.ms);
    if (!c.gpu_ms.empty()) {
        const Summary gpu = summarize(c.gpu_ms);
        r.gpu_ms_median = gpu.median;
        r.gpu_ms_p95 = gpu.p95;
    }
    r.fragments_mean = mean_of(c.fragments);
    r.draw_calls = c.draw_calls / frames;
    r.shells = c.shells / frames;
    r.psnr = psnr;
    r.ssim = ssim;
    r.psnr_min = *std::min_element(r.psnr.begin(), r.psnr.end());
    r.psnr_mean = mean_of(r.psnr);
    r.ssim_min = *std::min_element(r.ssim.begin(), r.ssim.end());
    r.ssim_mean = mean_of(r.ssim);
    return r;
}

} // namespace

bool run_render_bench(const RenderBenchDesc& desc, RenderBenchResult* out, std::string* error) {
    PlatformDesc pd;
    pd.width = desc.width;
    pd.height = desc.height;
    pd.headless_api = desc.headless_api;
    std::unique_ptr<Platform> platform = create_headless_platform(pd, error);
    if (!platform) return false;

    DemoWorldDesc wd;
    wd.seed = desc.seed;
    wd.tribbles = desc.tribbles;
    wd.camera = CameraMode::Flight;
    wd.music_path = desc.music_path;
    DemoWorld world(wd);
    Settings world_settings;
    for (const std::string& a : desc.assignments)
        if (!world_settings.set_assignment(a, error)) return false;
    Tunables world_tunables = world_settings.values();
    // Frames are far apart in time: let physics take every step between them.
    world_tunables.physics.max_steps = 100;

    const std::vector<BenchRowSpec> specs = bench_row_specs();
    std::vector<std::unique_ptr<Contestant>> rows;
    for (const BenchRowSpec& spec : specs) {
        rows.push_back(std::make_unique<Contestant>());
        if (!make_contestant(spec, desc, world.room(), false, rows.back().get(), error)) return false;
    }
    // Extra renderers that are not rows: `high` timed pass by pass with the
    // overlay shown, and `high` with and without the shadow cache on a still frame.
    const BenchRowSpec high = *std::find_if(specs.begin(), specs.end(), [](const BenchRowSpec& r) { return r.name == "high"; });
    Contestant passes, cache_on, cache_off;
    if (!make_contestant(high, desc, world.room(), true, &passes, error) ||
        !make_contestant(high, desc, world.room(), false, &cache_on, error) ||
        !make_contestant(high, desc, world.room(), false, &cache_off, error))
        return false;
    passes.renderer.set_pass_timing(true);
    cache_on.tunables.shadow.cache = true;
    cache_on.renderer.set_shadow(cache_on.tunables.shadow);
    cache_off.tunables.shadow.cache = false;
    cache_off.renderer.set_shadow(cache_off.tunables.shadow);
    if (!world.init(world_tunables, error)) return false;

    out->renderer = rows[0]->renderer.gl_renderer();
    out->width = desc.width;
    out->height = desc.height;
    out->frames = desc.frames;
    out->flight_seconds = FlightCamera(world.room()).eye.period();
    const double dt = out->flight_seconds / desc.frames;

    std::vector<Contestant*> order;
    for (auto& r : rows) order.push_back(r.get());
    order.insert(order.end(), {&passes, &cache_on, &cache_off});
    std::vector<std::vector<double>> psnr(rows.size()), similarity(rows.size());
    FrameView view, still;
    const InputFrame no_input;
    for (int f = 0; f < desc.frames; ++f) {
        world.update(f == 0 ? 0.0 : dt, no_input, desc.width, desc.height, &view);
        if (f == 0) still = view;
        for (std::size_t k = 0; k < order.size(); ++k) {
            Contestant& c = *order[(k + std::size_t(f)) % order.size()];
            const bool still_frame = &c == &cache_on || &c == &cache_off;
            draw_timed(c, still_frame ? still : view, *platform, !still_frame && &c != &passes);
        }
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const double p = compare_images(rows[0]->image, rows[i]->image, 8).psnr_db;
            psnr[i].push_back(std::isfinite(p) ? std::min(p, kPsnrIdentical) : kPsnrIdentical);
            similarity[i].push_back(i == 0 ? 1.0 : ssim(rows[0]->image, rows[i]->image));
        }
        if (desc.progress) desc.progress(f + 1, desc.frames);
    }

    out->rows.clear();
    for (std::size_t i = 0; i < rows.size(); ++i)
        out->rows.push_back(finish_row(specs[i], *rows[i], psnr[i], similarity[i], desc.frames));
    out->high_passes = median_passes(passes.passes);
    // GPU passes from the high row itself: the pass-timed renderer's
    // glFinish between passes would leave the GPU idle inside its stamps.
    std::size_t high_row = 0;
    while (specs[high_row].name != high.name) ++high_row;
    out->gpu_timed = rows[high_row]->renderer.has_gpu_time();
    out->gpu_reason = rows[high_row]->renderer.gpu_time_reason();
    if (!rows[high_row]->gpu_passes.empty()) out->high_passes_gpu = median_passes(rows[high_row]->gpu_passes);
    out->shadow_cache.ms_on = summarize(cache_on.ms).median;
    out->shadow_cache.ms_off = summarize(cache_off.ms).median;
    out->shadow_cache.renders_on = cache_on.renderer.shadow_stats().renders;
    out->shadow_cache.frames = desc.frames;
    return true;
}

} // namespace tribbles
