// The shadow-map sweep for the benchmark: shadow.size 512..4096 x shadow.pcf
// 1/3/5 and shadows off, against the 4096 / 5x5 reference, in one process.
// Every configuration has its own renderer in one OSMesa context and they
// take turns frame by frame (each frame starting with a different one), so
// the machine's noise falls on all of them alike. The default camera watches
// the room while the light runs one whole loop, zenith to grazing; bodies
// hop as in the demo. Prints ms per frame (median and p95 of draw + glFinish)
// and PSNR against the reference at the same frame (mean and minimum).
// Then a still scene (light pinned, bodies frozen) at the high preset's
// 2048/3 with shadow.cache off and on: what keeping the map saves.
//   tribbles_shadow_bench [--size WxH] [--frames N] [--out FILE.tsv]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>

#include "physics/physics_world.h"
#include "demo/demo_world.h"
#include "camera/free_fly_camera.h"
#include "core/data_paths.h"
#include "core/image_compare.h"
#include "core/summary_stats.h"
#include "light/light_path.h"
#include "platform/platform.h"
#include "render/renderer.h"

using namespace tribbles;

namespace {

struct Row {
    std::string name;
    bool enabled;
    int size, pcf;
    Tunables tunables;
    Renderer renderer;
    std::vector<double> ms, psnr;
    Image image; // this frame's
};

int fail(const std::string& message) {
    std::fprintf(stderr, "tribbles_shadow_bench: %s\n", message.c_str());
    return 1;
}

using Rows = std::vector<std::unique_ptr<Row>>;

// The sweep's renderers: the reference, shadows off, every size x pcf, and
// (in *still) 2048/3 with the cache off and on for the still scene.
bool make_rows(const DataPaths& paths, const Room& room, Rows* rows, Rows* still, std::string* error) {
    const auto add = [&](const std::string& name, bool enabled, int size, int pcf) {
        auto r = std::make_unique<Row>();
        r->name = name;
        r->enabled = enabled;
        r->size = size;
        r->pcf = pcf;
        r->tunables.shadow.enabled = enabled;
        r->tunables.shadow.size = size;
        r->tunables.shadow.pcf = pcf;
        r->tunables.shadow.cache = false; // every frame measured as if the light moved
        RendererDesc rd = renderer_desc(r->tunables, paths.shaders(), room);
        if (!r->renderer.init(rd, error)) return false;
        rows->push_back(std::move(r));
        return true;
    };
    if (!add("reference 4096/5", true, 4096, 5) || !add("off", false, 512, 1)) return false;
    for (int size : {512, 1024, 2048, 4096})
        for (int pcf : {1, 3, 5})
            if (!(size == 4096 && pcf == 5) && !add(std::to_string(size) + "/" + std::to_string(pcf), true, size, pcf))
                return false;
    for (int cache : {0, 1}) {
        if (!add(cache ? "2048/3 still, cache on" : "2048/3 still, cache off", true, 2048, 3)) return false;
        rows->back()->tunables.shadow.cache = cache;
        rows->back()->renderer.set_shadow(rows->back()->tunables.shadow);
        still->push_back(std::move(rows->back()));
        rows->pop_back();
    }
    return true;
}

// Every row draws every frame (the order rotating), the moving rows compared
// with the reference; the still rows draw frame 0 again and again.
bool run_frames(Platform& platform, const Room& room, int width, int height, int frames, Rows& rows, Rows& still,
                std::string* error) {
    PhysicsDesc physics_desc;
    physics_desc.seed = 1;
    physics_desc.tribbles = 24;
    physics_desc.room = room;
    physics_desc.scripted = default_scripted_path(room);
    PhysicsWorld bodies;
    if (!bodies.init(physics_desc, error)) return false;
    FreeFlyCamera camera;
    LightPath light; // one loop per minute: frame f is second f * 60 / frames of the loop
    FrameView view;
    view.width = width;
    view.height = height;
    view.view = camera.view_matrix();
    view.projection = glm::perspective(1.0472f, float(width) / height, 0.05f, 100.0f);
    view.eye = camera.position;
    const double step = 1.0 / 120, seconds_per_frame = 60.0 / frames;
    double sim = 0;
    FrameView still_view;
    for (int f = 0; f < frames; ++f) {
        view.time = f * seconds_per_frame;
        while (sim + step <= view.time + 1e-9) {
            bodies.step();
            sim += step;
        }
        bodies.interpolate(1.0, &view.bodies);
        const LightSample sun = light.at(view.time);
        view.light_direction = sun.direction;
        view.light_marker = sun.marker;
        view.light_color = sun.color;
        view.ambient_color = sun.ambient;
        if (f == 0) still_view = view;
        const std::size_t all = rows.size() + still.size();
        for (std::size_t k = 0; k < all; ++k) {
            const std::size_t i = (k + std::size_t(f)) % all;
            Row& r = i < rows.size() ? *rows[i] : *still[i - rows.size()];
            RenderCounters counters;
            const auto t0 = std::chrono::steady_clock::now();
            r.renderer.draw(i < rows.size() ? view : still_view, &counters);
            glFinish();
            r.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            if (i < rows.size()) platform.read_pixels(&r.image);
        }
        for (auto& r : rows) {
            const double p = compare_images(rows[0]->image, r->image, 8).psnr_db;
            r->psnr.push_back(std::isfinite(p) ? p : 99.0);
        }
        std::fprintf(stderr, "\rframe %d/%d", f + 1, frames);
    }
    std::fputc('\n', stderr);
    return true;
}

bool print_results(const Rows& rows, const Rows& still, int frames, const std::string& out) {
    FILE* tsv = out.empty() ? nullptr : std::fopen(out.c_str(), "w");
    if (!out.empty() && !tsv) return false;
    if (tsv) std::fprintf(tsv, "config\tsize\tpcf\tms_median\tms_p95\tpsnr_mean_db\tpsnr_min_db\n");
    std::printf("| config | ms median | ms p95 | PSNR mean (dB) | PSNR min (dB) |\n|---|---|---|---|---|\n");
    for (const auto& r : rows) {
        const Summary ms = summarize(r->ms);
        double mean = 0, lowest = 1e9;
        for (double p : r->psnr) mean += p / double(r->psnr.size()), lowest = std::min(lowest, p);
        std::printf("| %s | %.1f | %.1f | %.2f | %.2f |\n", r->name.c_str(), ms.median, ms.p95, mean, lowest);
        if (tsv) std::fprintf(tsv, "%s\t%d\t%d\t%.3f\t%.3f\t%.3f\t%.3f\n", r->enabled ? "shadow" : "off", r->size, r->pcf,
                              ms.median, ms.p95, mean, lowest);
    }
    std::printf("\n| still scene | ms median | ms p95 | map renders |\n|---|---|---|---|\n");
    for (const auto& r : still) {
        const Summary ms = summarize(r->ms);
        std::printf("| %s | %.1f | %.1f | %llu of %d |\n", r->name.c_str(), ms.median, ms.p95,
                    (unsigned long long)r->renderer.shadow_stats().renders, frames);
    }
    if (tsv) std::fclose(tsv);
    return true;
}

} // namespace

int main(int argc, char** argv) {
    int width = 640, height = 360, frames = 60;
    std::string out;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--size" && i + 1 < argc && std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2) ++i;
        else if (a == "--frames" && i + 1 < argc && (frames = std::atoi(argv[i + 1])) > 0) ++i;
        else if (a == "--out" && i + 1 < argc) out = argv[++i];
        else {
            std::fprintf(stderr, "usage: tribbles_shadow_bench [--size WxH] [--frames N] [--out FILE.tsv]\n");
            return 2;
        }
    }
    std::string error;
    PlatformDesc pd;
    pd.width = width;
    pd.height = height;
    std::unique_ptr<Platform> platform = create_headless_platform(pd, &error);
    if (!platform) return fail(error);
    DataPaths paths;
    if (!find_data_paths(argv[0], &paths, &error)) return fail(error);
    Room room;
    Rows rows, still;
    if (!make_rows(paths, room, &rows, &still, &error)) return fail(error);
    if (!run_frames(*platform, room, width, height, frames, rows, still, &error)) return fail(error);
    if (!print_results(rows, still, frames, out)) return fail("cannot write " + out);
    return 0;
}
