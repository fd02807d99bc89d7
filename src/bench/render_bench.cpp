#include "bench/render_bench.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>

#include "demo/demo_world.h"
#include "bench/perceptual.h"
#include "platform/platform.h"
#include "render/renderer.h"
#include "render/scaled_scene.h"

namespace tribbles {
namespace {

// One renderer drawing the shared frames with its own settings.
struct Contestant {
    Tunables tunables, preset;                  // the row's, and its preset's
    Renderer renderer;
    ScaledTarget scaled;                        // the scene at the row's render.scale
    Image image;
    bool overlay = false;                       // shows the overlay (pass timing only)
    std::vector<double> ms, gpu_ms, fragments;
    std::vector<PassTimes> passes, gpu_passes;
    double draw_calls = 0, shells = 0;
};

// What a renderer is for besides its row: the reference marks the pixels
// tribbles cover, a second reference draws the shadow term.
struct Role {
    bool overlay = false, coverage = false, shadow_term = false;
};

// Pixels whose shadow term is below this (of 255) are the shadow region:
// under 0.98, so 8-bit rounding of fur blended over a lit surface stays out.
constexpr int kShadowTermBelow = 250;
// The fur region: the pixels a tribble covers, grown by this many pixels.
constexpr int kFurMaskDilation = 2;

bool make_contestant(const BenchRowSpec& spec, const RenderBenchDesc& desc, const Room& room, Role role,
                     Contestant* c, std::string* error) {
    if (!row_tunables(spec, desc.assignments, &c->tunables, error, &c->preset)) return false;
    RendererDesc rd = renderer_desc(c->tunables, desc.shader_dir, room);
    rd.wait_for_counters = true;
    rd.overlay = role.overlay;
    rd.mark_coverage = role.coverage;
    rd.shadow_term = role.shadow_term;
    c->overlay = role.overlay;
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
    const AutoTunables& a = c.tunables.auto_quality; // low draws its scene smaller, as the app does
    if (draw_scene_scaled(c.renderer, c.scaled, view, scene_scale(view.height, a.scale, a.scale_min_height), &counters))
        c.renderer.draw_overlay(view, &counters);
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

std::string frame_png(const RenderBenchDesc& desc, const std::string& row, int frame) {
    std::string name;
    for (char ch : row) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    return desc.frames_dir + "/" + name + "_" + std::to_string(frame) + ".png";
}

// Every this many frames is scored against the reference.
int scoring_step(const RenderBenchDesc& desc) {
    return std::max(1, (desc.frames + desc.scored_frames - 1) / std::max(desc.scored_frames, 1));
}

// butteraugli's frames: scored ones, about kPerceptualFrames of them.
int perceptual_step(const RenderBenchDesc& desc) {
    const int step = scoring_step(desc), scored = (desc.frames + step - 1) / step;
    return step * std::max(1, (scored + kPerceptualFrames - 1) / kPerceptualFrames);
}

// The regions drawn over the reference for a reader to check: fur red,
// shadow blue, both magenta; elsewhere the reference darkened.
Image region_picture(const Image& reference, const PixelMask& fur, const PixelMask& shadow) {
    Image out = reference;
    for (std::size_t i = 0; i < fur.on.size(); ++i) {
        std::uint8_t* p = &out.rgba[i * 4];
        for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(p[c] / 3);
        if (fur.on[i]) p[0] = 255;
        if (shadow.on[i]) p[2] = 255;
    }
    return out;
}

// Saves the reference's and the perceptual rows' images of frame f, and its regions.
bool save_perceptual_frames(const RenderBenchDesc& desc, const std::vector<std::unique_ptr<Contestant>>& rows,
                            const std::vector<BenchRowSpec>& specs, int f, const PixelMask& fur,
                            const PixelMask& shadow, std::string* error) {
    if (desc.frames_dir.empty() || f % perceptual_step(desc) != 0) return true;
    if (!write_png(frame_png(desc, "regions", f), region_picture(rows[0]->image, fur, shadow), error)) return false;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if ((i == 0 || perceptual_row(specs[i])) && !write_png(frame_png(desc, specs[i].name, f), rows[i]->image, error))
            return false;
    return true;
}

// butteraugli on every saved pair of a perceptual row.
bool score_perceptual(const RenderBenchDesc& desc, std::vector<RowResult>* rows, std::string* error) {
    if (desc.frames_dir.empty()) return true;
    for (RowResult& r : *rows) {
        if (!perceptual_row(r.spec)) continue;
        double sum = 0;
        for (int f = 0; f < desc.frames; f += perceptual_step(desc)) {
            double score = 0;
            if (!butteraugli_score(frame_png(desc, rows->front().spec.name, f), frame_png(desc, r.spec.name, f),
                                   &score, error))
                return false;
            r.butteraugli_max = std::max(r.butteraugli_max, score);
            sum += score;
            ++r.butteraugli_frames;
        }
        r.butteraugli_mean = sum / std::max(r.butteraugli_frames, 1);
    }
    return true;
}

// The world's tunables: the user's --set over the defaults.
bool world_tunables(const RenderBenchDesc& desc, Tunables* out, std::string* error) {
    Settings s;
    for (const std::string& a : desc.assignments)
        if (!s.set_assignment(a, error)) return false;
    *out = s.values();
    // Frames are far apart in time: let physics take every step between them.
    out->physics.max_steps = 100;
    return true;
}

// Renderers that are not rows: every preset timed pass by pass with the
// overlay shown, `high` with and without the shadow cache on a still frame,
// `high` with and without the kept walls (shadow.static_cache, the full
// cache off) under a still light and camera while the tribbles move, and the reference's shadow term (its map and filter; 32 shells are plenty
// for where the fur's shadow falls, at a quarter of the cost).
struct Extras {
    std::vector<std::unique_ptr<Contestant>> passes; // one per preset row
    std::vector<std::size_t> passes_row;             // ... and its row
    Contestant cache_on, cache_off, static_on, static_off, shade;
};

// A copy of `frame` seen from `still`'s camera under its light: only the tribbles move.
void hold_camera_and_light(const FrameView& still, FrameView* frame) {
    frame->view = still.view;
    frame->projection = still.projection;
    frame->eye = still.eye;
    frame->light_direction = still.light_direction;
    frame->light_marker = still.light_marker;
}

void set_shadow_caches(Contestant& c, bool cache, bool static_cache) {
    c.tunables.shadow.cache = cache;
    c.tunables.shadow.static_cache = static_cache;
    c.renderer.set_shadow(c.tunables.shadow);
}

bool make_extras(const std::vector<BenchRowSpec>& specs, const RenderBenchDesc& desc, const Room& room, Extras* x,
                 std::string* error) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].group != RowGroup::Preset) continue;
        x->passes.push_back(std::make_unique<Contestant>());
        x->passes_row.push_back(i);
        if (!make_contestant(specs[i], desc, room, Role{true, false, false}, x->passes.back().get(), error))
            return false;
        x->passes.back()->renderer.set_pass_timing(true);
    }
    const BenchRowSpec high = *std::find_if(specs.begin(), specs.end(), [](const BenchRowSpec& r) { return r.name == "high"; });
    BenchRowSpec shade_spec = specs[0];
    shade_spec.change = [reference = specs[0].change](Tunables& t) {
        if (reference) reference(t);
        t.fur.shells = 32;
    };
    if (!make_contestant(high, desc, room, Role{}, &x->cache_on, error) ||
        !make_contestant(high, desc, room, Role{}, &x->cache_off, error) ||
        !make_contestant(high, desc, room, Role{}, &x->static_on, error) ||
        !make_contestant(high, desc, room, Role{}, &x->static_off, error) ||
        !make_contestant(shade_spec, desc, room, Role{false, false, true}, &x->shade, error))
        return false;
    set_shadow_caches(x->cache_on, true, false);
    set_shadow_caches(x->cache_off, false, false);
    set_shadow_caches(x->static_on, false, true);
    set_shadow_caches(x->static_off, false, false);
    x->static_on.renderer.set_pass_timing(true);
    x->static_off.renderer.set_pass_timing(true);
    return true;
}

// The row's result: its timings and counts (its errors are added by the caller).
RowResult finish_row(const BenchRowSpec& spec, const Contestant& c) {
    const double frames = double(std::max<std::size_t>(c.ms.size(), 1)); // the frames it drew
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
    return r;
}

// The caches' pairs (still frame, held light) draw every this many frames:
// a median needs fewer frames than the flight's errors, and at 720p they
// were a tenth of the run.
constexpr int kCacheFrameEvery = 4;

// Every renderer of the run, and the errors of the rows.
struct Field {
    std::vector<BenchRowSpec> specs;
    std::vector<std::unique_ptr<Contestant>> rows; // rows[0] is the reference
    Extras extras;
    std::vector<Contestant*> order;  // turns, rotated each frame
    std::vector<bool> scored_only;   // ... whether it draws on scored frames only
    std::vector<ErrorSeries> errors; // one per row
};

bool make_field(const RenderBenchDesc& desc, const Room& room, Field* x, std::string* error) {
    x->specs = bench_row_specs();
    for (const BenchRowSpec& spec : x->specs) {
        x->rows.push_back(std::make_unique<Contestant>());
        if (!make_contestant(spec, desc, room, Role{false, x->rows.size() == 1, false}, x->rows.back().get(), error))
            return false;
    }
    if (!make_extras(x->specs, desc, room, &x->extras, error)) return false;
    // The shadow-term reference draws with the reference's own map, right
    // after it (its turn is the reference's).
    x->extras.shade.renderer.borrow_shadow_map(&x->rows[0]->renderer);
    for (std::size_t i = 0; i < x->rows.size(); ++i) {
        x->order.push_back(x->rows[i].get());
        x->scored_only.push_back(i == 0 || x->specs[i].scored_frames_only);
    }
    for (auto& p : x->extras.passes) x->order.push_back(p.get());
    Extras& e = x->extras;
    x->order.insert(x->order.end(), {&e.cache_on, &e.cache_off, &e.static_on, &e.static_off});
    x->scored_only.resize(x->order.size(), false);
    x->errors.resize(x->rows.size());
    return true;
}

// Draws every renderer on every frame and scores the rows against the reference.
bool draw_frames(const RenderBenchDesc& desc, DemoWorld& world, Platform& platform, double dt, Field& x,
                 std::string* error) {
    Contestant &reference = *x.rows[0], &shade = x.extras.shade;
    PixelMask covered{desc.width, desc.height, {}};
    FrameView view, still, casters_move;
    const InputFrame no_input;
    const Extras& e = x.extras;
    for (int f = 0; f < desc.frames; ++f) {
        world.update(f == 0 ? 0.0 : dt, no_input, desc.width, desc.height, &view);
        if (f == 0) still = view;
        casters_move = view;
        hold_camera_and_light(still, &casters_move);
        const bool scored = f % scoring_step(desc) == 0;
        for (std::size_t k = 0; k < x.order.size(); ++k) {
            const std::size_t turn = (k + std::size_t(f)) % x.order.size();
            Contestant& c = *x.order[turn];
            const bool still_frame = &c == &e.cache_on || &c == &e.cache_off;
            const bool held = &c == &e.static_on || &c == &e.static_off;
            if ((still_frame || held) && f % kCacheFrameEvery != 0) continue;
            if (x.scored_only[turn] && !scored) continue;
            draw_timed(c, still_frame ? still : held ? casters_move : view, platform,
                       scored && !still_frame && !held && !c.overlay);
            if (&c != &reference) continue;
            c.renderer.read_coverage(desc.width, desc.height, &covered.on);
            draw_timed(shade, view, platform, true);
        }
        if (desc.progress) desc.progress(f + 1, desc.frames);
        if (!scored) continue;
        // Every row against the reference, the reference too (exact: computed, not assumed).
        const PixelMask fur = dilate(covered, kFurMaskDilation);
        const PixelMask shadow = shadow_region(shade.image, kShadowTermBelow);
        for (std::size_t i = 0; i < x.rows.size(); ++i)
            x.errors[i].add(frame_error(reference.image, x.rows[i]->image, fur, shadow));
        if (!save_perceptual_frames(desc, x.rows, x.specs, f, fur, shadow, error)) return false;
    }
    return true;
}

// The rows' results, the pass splits and the shadow cache's.
bool collect_results(const RenderBenchDesc& desc, const Field& x, RenderBenchResult* out, std::string* error) {
    out->rows.clear();
    for (std::size_t i = 0; i < x.rows.size(); ++i) {
        RowResult r = finish_row(x.specs[i], *x.rows[i]);
        r.error = x.errors[i];
        r.err = summarize_errors(x.errors[i]);
        out->rows.push_back(std::move(r));
    }
    if (!score_perceptual(desc, &out->rows, error)) return false;
    for (std::size_t k = 0; k < x.extras.passes.size(); ++k) {
        RowResult& r = out->rows[x.extras.passes_row[k]];
        r.has_passes = true;
        r.passes = median_passes(x.extras.passes[k]->passes);
        if (r.spec.name == "high") out->high_passes = r.passes;
    }
    // GPU passes from the high row itself: the pass-timed renderer's
    // glFinish between passes would leave the GPU idle inside its stamps.
    std::size_t high_row = 0;
    while (x.specs[high_row].name != "high") ++high_row;
    const Contestant& high = *x.rows[high_row];
    out->gpu_timed = high.renderer.has_gpu_time();
    out->gpu_reason = high.renderer.gpu_time_reason();
    if (!high.gpu_passes.empty()) out->high_passes_gpu = median_passes(high.gpu_passes);
    const Extras& e = x.extras;
    out->shadow_cache.ms_on = summarize(e.cache_on.ms).median;
    out->shadow_cache.ms_off = summarize(e.cache_off.ms).median;
    out->shadow_cache.renders_on = e.cache_on.renderer.shadow_stats().renders;
    out->shadow_cache.frames = int(e.cache_on.ms.size());
    out->static_cache.ms_on = summarize(e.static_on.ms).median;
    out->static_cache.ms_off = summarize(e.static_off.ms).median;
    out->static_cache.kept = e.static_on.renderer.shadow_stats().static_kept;
    out->static_cache.renders = e.static_on.renderer.shadow_stats().renders;
    out->static_cache.shadow_ms_on = median_passes(e.static_on.passes).shadow_ms;
    out->static_cache.shadow_ms_off = median_passes(e.static_off.passes).shadow_ms;
    out->static_cache.frames = int(e.static_on.ms.size());
    return true;
}

// Rounds of the fill-rate probe before and after the frames.
constexpr int kFillRounds = 3;

} // namespace

bool perceptual_row(const BenchRowSpec& spec) { return spec.group == RowGroup::Preset || spec.name == "high, no fur"; }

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
    Tunables world_setup;
    if (!world_tunables(desc, &world_setup, error)) return false;
    Field field;
    if (!make_field(desc, world.room(), &field, error) || !world.init(world_setup, error)) return false;

    out->renderer = field.rows[0]->renderer.gl_renderer();
    out->width = desc.width;
    out->height = desc.height;
    out->frames = desc.frames;
    out->scored_frames = (desc.frames + scoring_step(desc) - 1) / scoring_step(desc);
    out->flight_seconds = FlightCamera(world.room()).eye.period();
    out->fill_rate = FillRate{};
    // The limit in the same process, before and after: the machine's load
    // falls on it as on the rows.
    if (!measure_fill_rate(desc.shader_dir, desc.width, desc.height, kFillRounds, &out->fill_rate, error) ||
        !draw_frames(desc, world, *platform, out->flight_seconds / desc.frames, field, error) ||
        !measure_fill_rate(desc.shader_dir, desc.width, desc.height, kFillRounds, &out->fill_rate, error))
        return false;
    return collect_results(desc, field, out, error);
}

} // namespace tribbles
