// A quick A/B look at render cost for whoever tunes the renderer: several
// settings (each "--row 'NAME=V NAME=V'" on top of --quality, or of "quality=Q" in the row) draw the same
// flight frames in turn, each pass timed (glFinish between passes), plus the
// whole frame's CPU time on this thread, pass by pass (run with LP_NUM_THREADS=0 so
// llvmpipe rasterises here: immune to other processes' load), fragments,
// and each row's PSNR, fur-region and shadow-region SSIM (the benchmark's
// regions) against the first row; a row with render.scale < 1 is
// drawn that much smaller and upsampled, as in a window ("--music PATH": the world moves
// to that track, as the benchmark's does, so frame f is the benchmark's frame
// f; "--seconds S": the frames spread over the flight's first S seconds
// (default 36; 1 is the headless run's first 60 frames at 60 fps); "--from F": draw from frame F on; "--per-frame": each frame's
// fur-region SSIM; "--save DIR": every row's frames as DIR/row<k>_<f>.png). Not a benchmark of record:
// tribbles --bench is (docs/bench.md).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/region_error.h"
#include "core/image_compare.h"
#include "core/tunable.h"
#include "core/summary_stats.h"
#include "demo/demo_world.h"
#include "demo/tunables.h"
#include "platform/platform.h"
#include "render/renderer.h"
#include "render/scaled_scene.h"

using namespace tribbles;

namespace {

struct Row {
    std::string sets;
    Renderer renderer;
    AutoTunables scaling; // render.scale (and its min height): drawn that much smaller, upsampled as the app does
    ScaledTarget target; // for scale < 1
    Image image;
    std::vector<double> cpu, shadow, opaque, fur, fragments, psnr, fur_ssim, shadow_ssim;
    // The first row only: its shadow term (the benchmark's shadow region,
    // pixels whose term is below kShadowTermBelow), on the first row's map.
    std::unique_ptr<Renderer> shade;
    Image shade_image;
};

constexpr int kShadowTermBelow = 250; // as the benchmark's (bench/render_bench.cpp)

// A row from "--row" text: NAME=V settings on top of the preset, and
// optionally "quality=Q" (that row's preset, e.g. the first row at
// reference, so every row's error is against the truth) and "shaders=DIR"
// (that row's shader folder, an edited copy). 0, or the exit status with *error.
int add_row(const std::string& sets, const std::string& quality, const std::string& shaders, const Room& room,
            std::vector<std::unique_ptr<Row>>* rows, std::string* error) {
    std::string row_quality = quality, dir = shaders;
    std::vector<std::string> assignments;
    std::istringstream in(sets);
    for (std::string a; in >> a;)
        if (a.rfind("quality=", 0) == 0) row_quality = a.substr(8);
        else if (a.rfind("shaders=", 0) == 0) dir = a.substr(8);
        else assignments.push_back(a);
    Settings s;
    Quality q;
    if (!parse_quality(row_quality, &q)) {
        *error = "bad quality";
        return 2;
    }
    s.apply_quality(q);
    for (const std::string& a : assignments)
        if (!s.set_assignment(a, error)) return 2;
    rows->push_back(std::make_unique<Row>());
    Row& row = *rows->back();
    row.sets = sets;
    RendererDesc rd = renderer_desc(s.values(), dir, room);
    rd.wait_for_counters = true;
    row.scaling = s.values().auto_quality;
    rd.mark_coverage = rows->size() == 1; // the first row marks the fur region
    if (!row.renderer.init(rd, error)) return 1;
    row.renderer.set_pass_timing(true);
    if (rows->size() == 1) {
        rd.mark_coverage = false;
        rd.shadow_term = true;
        row.shade = std::make_unique<Renderer>();
        if (!row.shade->init(rd, error)) return 1;
        row.shade->borrow_shadow_map(&row.renderer);
    }
    return 0;
}

void print_table(const std::vector<std::unique_ptr<Row>>& rows) {
    std::printf("%-40s %9s %9s %9s %9s %7s %10s %8s %s %s\n", "row", "cpu_ms", "shadow", "opaque", "fur", "fur_x", "frags_M",
                "psnr_min", "fur_ssim_min/mean", "shadow_ssim_mean");
    for (auto& r : rows) {
        double frag = 0, pmin = 1e9, fmin = 1, fmean = 0, smean = 0;
        for (double x : r->shadow_ssim) smean += x / r->shadow_ssim.size();
        for (double x : r->fur_ssim) fmin = std::min(fmin, x), fmean += x / r->fur_ssim.size();
        for (double x : r->fragments) frag += x / r->fragments.size();
        for (double x : r->psnr) pmin = std::min(pmin, x);
        // fur_x: the median of each frame's fur ms over the first row's, the
        // same frame drawn moments apart (steadier than the medians' ratio
        // on a loaded machine).
        std::vector<double> fur_x;
        for (std::size_t f = 0; f < r->fur.size(); ++f)
            if (rows[0]->fur[f] > 0) fur_x.push_back(r->fur[f] / rows[0]->fur[f]);
        std::printf("%-40s %9.1f %9.1f %9.1f %9.1f %7.3f %10.2f %8.1f %.4f/%.4f %.4f\n",
                    r->sets.empty() ? "(preset)" : r->sets.c_str(), summarize(r->cpu).median, summarize(r->shadow).median,
                    summarize(r->opaque).median, summarize(r->fur).median, summarize(fur_x).median, frag * 1e-6, pmin, fmin,
                    fmean, smean);
    }
}

// The row's frame, at its render.scale upsampled to the view's size (the
// app's AutoHost::draw without the overlay, auto off).
void draw_row(Row& r, FrameView view, RenderCounters* counters) {
    draw_scene_scaled(r.renderer, r.target, view, scene_scale(view.height, r.scaling.scale, r.scaling.scale_min_height), counters);
}

struct Args {
    int width = 640, height = 360, frames = 6, first = 0;
    double seconds = 36; // the span of the flight the frames are spread over
    std::string quality = "high", shaders = TRIBBLES_SHADER_DIR, music, save_dir;
    bool per_frame = false;
    std::vector<std::string> rows_sets;
};

Args parse_args(int argc, char** argv) {
    Args r;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--per-frame") {
            r.per_frame = true;
            continue;
        }
        if (i + 1 >= argc) break;
        const std::string v = argv[++i];
        if (a == "--size") std::sscanf(v.c_str(), "%dx%d", &r.width, &r.height);
        else if (a == "--frames") r.frames = std::atoi(v.c_str());
        else if (a == "--from") r.first = std::atoi(v.c_str());
        else if (a == "--seconds") r.seconds = std::atof(v.c_str());
        else if (a == "--quality") r.quality = v;
        else if (a == "--row") r.rows_sets.push_back(v);
        else if (a == "--music") r.music = v;
        else if (a == "--save") r.save_dir = v;
    }
    if (r.rows_sets.empty()) r.rows_sets.push_back("");
    return r;
}

} // namespace

int main(int argc, char** argv) {
    const Args args = parse_args(argc, argv);
    const int width = args.width, height = args.height, frames = args.frames, first = args.first;
    std::string error;
    PlatformDesc pd;
    pd.width = width;
    pd.height = height;
    std::unique_ptr<Platform> platform = create_headless_platform(pd, &error);
    if (!platform) return std::fprintf(stderr, "%s\n", error.c_str()), 1;
    DemoWorldDesc wd;
    wd.camera = CameraMode::Flight;
    wd.music_path = args.music;
    DemoWorld world(wd);
    std::vector<std::unique_ptr<Row>> rows;
    for (const std::string& sets : args.rows_sets) {
        const int status = add_row(sets, args.quality, args.shaders, world.room(), &rows, &error);
        if (status) return std::fprintf(stderr, "%s\n", error.c_str()), status;
    }
    Tunables setup = Settings().values();
    setup.physics.max_steps = 100;
    if (!world.init(setup, &error)) return std::fprintf(stderr, "%s\n", error.c_str()), 1;
    const double dt = args.seconds / frames;
    PixelMask covered{width, height, {}};
    FrameView view;
    const InputFrame no_input;
    for (int f = 0; f < frames; ++f) {
        world.update(f == 0 ? 0.0 : dt, no_input, width, height, &view);
        if (f < first) continue;
        if (f == first) // untimed: llvmpipe compiles shader variants at their first draw
            for (auto& r : rows) {
                RenderCounters counters;
                draw_row(*r, view, &counters);
                glFinish();
                r->renderer.collect_counters();
            }
        for (std::size_t k = 0; k < rows.size(); ++k) {
            Row& r = *rows[(k + std::size_t(f)) % rows.size()];
            RenderCounters counters;
            const double t0 = thread_cpu_ms();
            draw_row(r, view, &counters);
            glFinish();
            r.cpu.push_back(thread_cpu_ms() - t0);
            const PassTimes p = r.renderer.pass_cpu_times();
            r.shadow.push_back(p.shadow_ms);
            r.opaque.push_back(p.opaque_ms);
            r.fur.push_back(p.fur_ms);
            const gl::GpuFrameResult g = r.renderer.collect_counters();
            if (g.valid) r.fragments.push_back(g.fragments);
            platform->read_pixels(&r.image);
            if (&r != rows[0].get()) continue;
            r.renderer.read_coverage(width, height, &covered.on);
            RenderCounters untimed;
            r.shade->draw(view, &untimed);
            platform->read_pixels(&r.shade_image);
        }
        const PixelMask fur = dilate(covered, 2), shadow = shadow_region(rows[0]->shade_image, kShadowTermBelow);
        for (auto& r : rows) {
            const FrameError e = frame_error(rows[0]->image, r->image, fur, shadow);
            r->psnr.push_back(e.psnr);
            if (e.fur.pixels > 0) r->fur_ssim.push_back(e.fur.ssim);
            if (e.shadow.pixels > 0) r->shadow_ssim.push_back(e.shadow.ssim);
            if (args.per_frame) std::printf("frame %d row %d fur_ssim %.4f\n", f, int(&r - &rows[0]), e.fur.ssim);
            if (!args.save_dir.empty())
                write_png(args.save_dir + "/row" + std::to_string(&r - &rows[0]) + "_" + std::to_string(f) + ".png", r->image, &error);
        }
    }
    print_table(rows);
    return 0;
}
