// tribbles-soak: a long headless run of the demo's own world and renderer
// (DemoWorld + Renderer on OSMesa, as the app wires them), checking that
// nothing grows or goes bad over time: resident memory and its peak after
// warm-up, the number of live GL objects of every kind (counted with glIs*),
// NaN bodies and GL errors. Frame-time drift (median of the first against the
// last tenth) is reported, not asserted: timing is no test.
//
// The world advances every frame on the virtual clock (1/fps), with the camera
// mode switched by an M press every --mode-seconds (60); the renderer draws every
// --render-every'th frame, so an hour of simulation stays minutes of wall time
// on llvmpipe. Prints a table and writes --json PATH; exits 1 when a check
// fails, 2 on a bad argument.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "demo/demo_world.h"
#include "demo/tunables.h"
#include "core/data_paths.h"
#include "core/json_writer.h"
#include "gfx/gl.h"
#include "gfx/gl_debug.h"
#include "platform/platform.h"
#include "render/renderer.h"

using namespace tribbles;

namespace {

struct Args {
    double minutes = 60;
    int fps = 60;
    int render_every = 60;
    int width = 160, height = 90;
    int tribbles = 24;
    std::string quality = "high";
    double warmup_fraction = 0.1;
    double mode_seconds = 60;
    double max_rss_growth_mib = 4;
    std::string json;
};

struct Memory {
    double rss_mib = 0, peak_mib = 0; // VmRSS, VmHWM
};

Memory read_memory() {
    Memory m;
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line)) {
        if (line.rfind("VmRSS:", 0) == 0) m.rss_mib = std::atof(line.c_str() + 6) / 1024.0;
        if (line.rfind("VmHWM:", 0) == 0) m.peak_mib = std::atof(line.c_str() + 6) / 1024.0;
    }
    return m;
}

// Live GL names of each kind. Names are handed out from 1 upwards (lowest
// free first in Mesa), so scanning up to the next fresh name sees them all.
struct GlObjects {
    static constexpr int kKinds = 8;
    int count[kKinds] = {};
    unsigned next_name[kKinds] = {};
    int total() const {
        int t = 0;
        for (int c : count) t += c;
        return t;
    }
};
const char* const kKindNames[GlObjects::kKinds] = {"buffers", "textures", "vertex_arrays", "framebuffers",
                                                    "renderbuffers", "programs", "shaders", "queries"};

GlObjects count_gl_objects() {
    GlObjects o;
    GLuint probe[4] = {};
    glGenBuffers(1, &probe[0]);
    glGenTextures(1, &probe[1]);
    glGenVertexArrays(1, &probe[2]);
    glGenFramebuffers(1, &probe[3]);
    GLuint rb = 0, q = 0;
    glGenRenderbuffers(1, &rb);
    glGenQueries(1, &q);
    const GLuint program = glCreateProgram(), shader = glCreateShader(GL_VERTEX_SHADER);
    const unsigned next[GlObjects::kKinds] = {probe[0], probe[1], probe[2], probe[3], rb, program, shader, q};
    glDeleteBuffers(1, &probe[0]);
    glDeleteTextures(1, &probe[1]);
    glDeleteVertexArrays(1, &probe[2]);
    glDeleteFramebuffers(1, &probe[3]);
    glDeleteRenderbuffers(1, &rb);
    glDeleteQueries(1, &q);
    glDeleteProgram(program);
    glDeleteShader(shader);
    for (int k = 0; k < GlObjects::kKinds; ++k) o.next_name[k] = next[k];
    const unsigned limit = std::max(4096u, *std::max_element(next, next + GlObjects::kKinds) + 64);
    for (GLuint n = 1; n < limit; ++n) {
        o.count[0] += glIsBuffer(n) == GL_TRUE;
        o.count[1] += glIsTexture(n) == GL_TRUE;
        o.count[2] += glIsVertexArray(n) == GL_TRUE;
        o.count[3] += glIsFramebuffer(n) == GL_TRUE;
        o.count[4] += glIsRenderbuffer(n) == GL_TRUE;
        o.count[5] += glIsProgram(n) == GL_TRUE;
        o.count[6] += glIsShader(n) == GL_TRUE;
        o.count[7] += glIsQuery(n) == GL_TRUE;
    }
    return o;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

bool parse_args(int argc, char** argv, Args* a) {
    for (int i = 1; i < argc; ++i) {
        const std::string k = argv[i];
        if (i + 1 >= argc) return false;
        const char* v = argv[++i];
        char* end = nullptr;
        const double x = std::strtod(v, &end);
        const bool number = end != v && *end == '\0' && std::isfinite(x) && x > 0;
        if (k == "--minutes" && number) a->minutes = x;
        else if (k == "--fps" && number && x <= 1000) a->fps = int(x);
        else if (k == "--render-every" && number) a->render_every = int(x);
        else if (k == "--tribbles" && number && x <= 5000) a->tribbles = int(x);
        else if (k == "--max-rss-growth-mib" && number) a->max_rss_growth_mib = x;
        else if (k == "--warmup" && number && x < 1) a->warmup_fraction = x;
        else if (k == "--mode-seconds" && number) a->mode_seconds = x;
        else if (k == "--quality") a->quality = v;
        else if (k == "--json") a->json = v;
        else if (k == "--size" && std::sscanf(v, "%dx%d", &a->width, &a->height) == 2 && a->width > 0 &&
                 a->height > 0 && a->width <= 8192 && a->height <= 8192) {
        } else return false;
    }
    return a->render_every >= 1 && a->fps >= 1;
}

} // namespace

int main(int argc, char** argv) {
    Args args;
    if (!parse_args(argc, argv, &args)) {
        std::fprintf(stderr,
                     "usage: tribbles-soak [--minutes M] [--fps F] [--render-every N] [--size WxH] [--tribbles N] "
                     "[--quality Q] [--warmup FRACTION] [--mode-seconds S] [--max-rss-growth-mib X] [--json PATH]\n");
        return 2;
    }
    std::string error;
    Settings settings;
    Quality quality;
    if (!parse_quality(args.quality, &quality)) {
        std::fprintf(stderr, "tribbles-soak: unknown quality '%s'\n", args.quality.c_str());
        return 2;
    }
    settings.apply_quality(quality);
    DataPaths paths;
    if (!find_data_paths(argv[0], &paths, &error)) {
        std::fprintf(stderr, "tribbles-soak: %s\n", error.c_str());
        return 1;
    }

    PlatformDesc pd;
    pd.width = args.width;
    pd.height = args.height;
    std::unique_ptr<Platform> platform = create_headless_platform(pd, &error);
    if (!platform) {
        std::fprintf(stderr, "tribbles-soak: %s\n", error.c_str());
        return 1;
    }
    DemoWorldDesc wd;
    wd.tribbles = args.tribbles;
    wd.music_path = paths.assets() + "/music/tribble_groove.ogg"; // beat on the virtual clock, looping
    DemoWorld world(wd);
    Renderer renderer;
    RendererDesc rd = renderer_desc(settings.values(), paths.shaders(), world.room());
    rd.wait_for_counters = true;
    if (!renderer.init(rd, &error) || !world.init(settings.values(), &error)) {
        std::fprintf(stderr, "tribbles-soak: %s\n", error.c_str());
        return 1;
    }

    const long long frames = (long long)std::llround(args.minutes * 60.0 * args.fps);
    const long long warmup_frame = (long long)(double(frames) * args.warmup_fraction);
    const long long frames_per_mode = std::max(1LL, (long long)std::llround(args.mode_seconds * args.fps));
    const double dt = 1.0 / args.fps;
    FrameView view;
    view.bodies.reserve(std::size_t(world.body_count()));
    InputFrame input;
    std::vector<double> draw_ms, update_ms;
    Memory warm_memory, start_memory = read_memory();
    std::vector<Memory> trace; // at every tenth of the run
    GlObjects warm_gl;
    long long nonfinite_bodies = 0, drawn = 0;
    double update_sum_ms = 0;
    const double t0 = platform->seconds();
    for (long long f = 0; f < frames; ++f) {
        input.begin_frame();
        if (f > 0 && f % frames_per_mode == 0) input.pressed.push_back(Key::M); // next camera mode
        const double u0 = platform->seconds();
        world.update(dt, input, args.width, args.height, &view);
        const double u1 = platform->seconds();
        update_sum_ms += (u1 - u0) * 1000.0;
        if (f % args.render_every == 0) {
            for (const BodyInstance& b : view.bodies)
                if (!std::isfinite(b.position.x) || !std::isfinite(b.position.y) || !std::isfinite(b.position.z))
                    ++nonfinite_bodies;
            RenderCounters counters;
            renderer.draw(view, &counters);
            gl::drain_errors("soak frame");
            platform->present();
            renderer.collect_counters();
            draw_ms.push_back((platform->seconds() - u1) * 1000.0);
            update_ms.push_back(update_sum_ms);
            update_sum_ms = 0;
            ++drawn;
        }
        if ((f + 1) % std::max(1LL, frames / 10) == 0) trace.push_back(read_memory());
        if (f == warmup_frame) {
            warm_memory = read_memory();
            warm_gl = count_gl_objects();
        }
    }
    const double wall_s = platform->seconds() - t0;
    const Memory end_memory = read_memory();
    const GlObjects end_gl = count_gl_objects();
    gl::drain_errors("soak end");
    const PhysicsStats& ps = world.physics().stats();

    const std::size_t tenth = std::max<std::size_t>(1, draw_ms.size() / 10);
    auto part = [&](const std::vector<double>& v, bool first) {
        return first ? std::vector<double>(v.begin(), v.begin() + std::ptrdiff_t(tenth))
                     : std::vector<double>(v.end() - std::ptrdiff_t(tenth), v.end());
    };
    const double draw_first = median(part(draw_ms, true)), draw_last = median(part(draw_ms, false));
    const double update_first = median(part(update_ms, true)), update_last = median(part(update_ms, false));
    const double rss_growth = end_memory.rss_mib - warm_memory.rss_mib;
    const double peak_growth = end_memory.peak_mib - warm_memory.peak_mib;

    std::printf("soak: %.1f simulated minutes, %lld frames at %d fps, %lld drawn at %dx%d (%s), %.0f s wall\n",
                args.minutes, frames, args.fps, drawn, args.width, args.height, args.quality.c_str(), wall_s);
    std::printf("  memory MiB        start %.1f   after warm-up rss %.1f peak %.1f   end rss %.1f peak %.1f"
                "   growth rss %+.2f peak %+.2f\n",
                start_memory.rss_mib, warm_memory.rss_mib, warm_memory.peak_mib, end_memory.rss_mib,
                end_memory.peak_mib, rss_growth, peak_growth);
    std::printf("  rss MiB by tenth ");
    for (const Memory& m : trace) std::printf(" %.1f", m.rss_mib);
    std::printf("\n  peak MiB by tenth");
    for (const Memory& m : trace) std::printf(" %.1f", m.peak_mib);
    std::printf("\n");
    std::printf("  GL objects        after warm-up %d   end %d\n", warm_gl.total(), end_gl.total());
    for (int k = 0; k < GlObjects::kKinds; ++k)
        std::printf("    %-14s  %4d -> %4d   (next name %u -> %u)\n", kKindNames[k], warm_gl.count[k], end_gl.count[k],
                    warm_gl.next_name[k], end_gl.next_name[k]);
    std::printf("  physics           steps %llu   nan_count %llu   escaped %llu   non-finite bodies drawn %lld\n",
                (unsigned long long)ps.steps, (unsigned long long)ps.nan_count, (unsigned long long)ps.escaped,
                nonfinite_bodies);
    std::printf("  GL errors         %llu\n", (unsigned long long)gl::error_count());
    std::printf("  draw ms (median)  first tenth %.2f   last tenth %.2f   (x%.2f)\n", draw_first, draw_last,
                draw_first > 0 ? draw_last / draw_first : 0.0);
    std::printf("  update ms per drawn frame (median, %d world frames)  first %.2f   last %.2f   (x%.2f)\n",
                args.render_every, update_first, update_last, update_first > 0 ? update_last / update_first : 0.0);

    if (!args.json.empty()) {
        JsonWriter j;
        j.begin_object();
        j.value("minutes", args.minutes).value("frames", frames).value("drawn", drawn).value("wall_s", wall_s);
        j.begin_object("memory_mib");
        j.value("start_rss", start_memory.rss_mib).value("warm_rss", warm_memory.rss_mib)
            .value("warm_peak", warm_memory.peak_mib).value("end_rss", end_memory.rss_mib)
            .value("end_peak", end_memory.peak_mib).value("rss_growth", rss_growth).value("peak_growth", peak_growth);
        j.end_object();
        j.begin_object("gl_objects");
        j.value("warm", warm_gl.total()).value("end", end_gl.total());
        j.end_object();
        j.value("nan_count", (long long)ps.nan_count).value("escaped", (long long)ps.escaped)
            .value("gl_errors", (long long)gl::error_count());
        j.begin_object("draw_ms");
        j.value("first_tenth", draw_first).value("last_tenth", draw_last);
        j.end_object();
        j.begin_object("update_ms");
        j.value("first_tenth", update_first).value("last_tenth", update_last);
        j.end_object();
        j.end_object();
        std::ofstream(args.json) << j.str() << "\n";
    }

    bool ok = true;
    auto check = [&](bool pass, const char* what) {
        if (!pass) std::fprintf(stderr, "tribbles-soak: FAIL: %s\n", what);
        ok = ok && pass;
    };
    // The peak is the measure: resident memory itself swings by ~15 MiB from
    // frame to frame (llvmpipe's scene buffers), so two samples of it say
    // little; a leak raises the peak.
    check(peak_growth < args.max_rss_growth_mib, "peak memory (VmHWM) grew after warm-up");
    bool gl_flat = true;
    for (int k = 0; k < GlObjects::kKinds; ++k) gl_flat = gl_flat && end_gl.count[k] <= warm_gl.count[k];
    check(gl_flat, "GL objects grew after warm-up");
    check(ps.nan_count == 0 && nonfinite_bodies == 0, "non-finite physics");
    check(ps.escaped == 0, "tribbles escaped the room");
    check(gl::error_count() == 0, "GL errors");
    return ok ? 0 : 1;
}
