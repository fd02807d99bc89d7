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
#include <memory>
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

// What a run saw: frame times, memory, GL objects, physics.
struct SoakResult {
    long long frames = 0, drawn = 0, nonfinite_bodies = 0;
    double wall_s = 0;
    std::vector<double> draw_ms, update_ms; // per drawn frame
    Memory start_memory, warm_memory, end_memory;
    std::vector<Memory> trace; // at every tenth of the run
    GlObjects warm_gl, end_gl;
    PhysicsStats physics;
    double draw_first = 0, draw_last = 0, update_first = 0, update_last = 0; // medians of the first/last tenth
    double rss_growth() const { return end_memory.rss_mib - warm_memory.rss_mib; }
    double peak_growth() const { return end_memory.peak_mib - warm_memory.peak_mib; }
};

// The demo's world and renderer on an OSMesa context, as the app wires them.
struct SoakScene {
    std::unique_ptr<Platform> platform;
    std::unique_ptr<DemoWorld> world;
    Renderer renderer;
};

bool make_scene(const Args& args, const char* argv0, SoakScene* scene, std::string* error) {
    Settings settings;
    Quality quality;
    if (!parse_quality(args.quality, &quality)) {
        *error = "unknown quality '" + args.quality + "'";
        return false;
    }
    settings.apply_quality(quality);
    DataPaths paths;
    if (!find_data_paths(argv0, &paths, error)) return false;
    PlatformDesc pd;
    pd.width = args.width;
    pd.height = args.height;
    scene->platform = create_headless_platform(pd, error);
    if (!scene->platform) return false;
    DemoWorldDesc wd;
    wd.tribbles = args.tribbles;
    wd.music_path = paths.assets() + "/music/tribble_groove.ogg"; // beat on the virtual clock, looping
    scene->world = std::make_unique<DemoWorld>(wd);
    RendererDesc rd = renderer_desc(settings.values(), paths.shaders(), scene->world->room());
    rd.wait_for_counters = true;
    return scene->renderer.init(rd, error) && scene->world->init(settings.values(), error);
}

// Advances the world every frame, draws every render_every'th.
SoakResult run_soak(const Args& args, SoakScene& scene) {
    SoakResult r;
    Platform& platform = *scene.platform;
    DemoWorld& world = *scene.world;
    r.frames = (long long)std::llround(args.minutes * 60.0 * args.fps);
    const long long warmup_frame = (long long)(double(r.frames) * args.warmup_fraction);
    const long long frames_per_mode = std::max(1LL, (long long)std::llround(args.mode_seconds * args.fps));
    const double dt = 1.0 / args.fps;
    FrameView view;
    view.bodies.reserve(std::size_t(world.body_count()));
    InputFrame input;
    r.start_memory = read_memory();
    double update_sum_ms = 0;
    const double t0 = platform.seconds();
    for (long long f = 0; f < r.frames; ++f) {
        input.begin_frame();
        if (f > 0 && f % frames_per_mode == 0) input.pressed.push_back(Key::M); // next camera mode
        const double u0 = platform.seconds();
        world.update(dt, input, args.width, args.height, &view);
        const double u1 = platform.seconds();
        update_sum_ms += (u1 - u0) * 1000.0;
        if (f % args.render_every == 0) {
            for (const BodyInstance& b : view.bodies)
                if (!std::isfinite(b.position.x) || !std::isfinite(b.position.y) || !std::isfinite(b.position.z))
                    ++r.nonfinite_bodies;
            RenderCounters counters;
            scene.renderer.draw(view, &counters);
            gl::drain_errors("soak frame");
            platform.present();
            scene.renderer.collect_counters();
            r.draw_ms.push_back((platform.seconds() - u1) * 1000.0);
            r.update_ms.push_back(update_sum_ms);
            update_sum_ms = 0;
            ++r.drawn;
        }
        if ((f + 1) % std::max(1LL, r.frames / 10) == 0) r.trace.push_back(read_memory());
        if (f == warmup_frame) {
            r.warm_memory = read_memory();
            r.warm_gl = count_gl_objects();
        }
    }
    r.wall_s = platform.seconds() - t0;
    r.end_memory = read_memory();
    r.end_gl = count_gl_objects();
    gl::drain_errors("soak end");
    r.physics = world.physics().stats();
    const std::size_t tenth = std::max<std::size_t>(1, r.draw_ms.size() / 10);
    auto part = [&](const std::vector<double>& v, bool first) {
        return first ? std::vector<double>(v.begin(), v.begin() + std::ptrdiff_t(tenth))
                     : std::vector<double>(v.end() - std::ptrdiff_t(tenth), v.end());
    };
    r.draw_first = median(part(r.draw_ms, true));
    r.draw_last = median(part(r.draw_ms, false));
    r.update_first = median(part(r.update_ms, true));
    r.update_last = median(part(r.update_ms, false));
    return r;
}

void print_report(const Args& args, const SoakResult& r) {
    const PhysicsStats& ps = r.physics;
    std::printf("soak: %.1f simulated minutes, %lld frames at %d fps, %lld drawn at %dx%d (%s), %.0f s wall\n",
                args.minutes, r.frames, args.fps, r.drawn, args.width, args.height, args.quality.c_str(), r.wall_s);
    std::printf("  memory MiB        start %.1f   after warm-up rss %.1f peak %.1f   end rss %.1f peak %.1f"
                "   growth rss %+.2f peak %+.2f\n",
                r.start_memory.rss_mib, r.warm_memory.rss_mib, r.warm_memory.peak_mib, r.end_memory.rss_mib,
                r.end_memory.peak_mib, r.rss_growth(), r.peak_growth());
    std::printf("  rss MiB by tenth ");
    for (const Memory& m : r.trace) std::printf(" %.1f", m.rss_mib);
    std::printf("\n  peak MiB by tenth");
    for (const Memory& m : r.trace) std::printf(" %.1f", m.peak_mib);
    std::printf("\n");
    std::printf("  GL objects        after warm-up %d   end %d\n", r.warm_gl.total(), r.end_gl.total());
    for (int k = 0; k < GlObjects::kKinds; ++k)
        std::printf("    %-14s  %4d -> %4d   (next name %u -> %u)\n", kKindNames[k], r.warm_gl.count[k],
                    r.end_gl.count[k], r.warm_gl.next_name[k], r.end_gl.next_name[k]);
    std::printf("  physics           steps %llu   nan_count %llu   escaped %llu   non-finite bodies drawn %lld\n",
                (unsigned long long)ps.steps, (unsigned long long)ps.nan_count, (unsigned long long)ps.escaped,
                r.nonfinite_bodies);
    std::printf("  GL errors         %llu\n", (unsigned long long)gl::error_count());
    std::printf("  draw ms (median)  first tenth %.2f   last tenth %.2f   (x%.2f)\n", r.draw_first, r.draw_last,
                r.draw_first > 0 ? r.draw_last / r.draw_first : 0.0);
    std::printf("  update ms per drawn frame (median, %d world frames)  first %.2f   last %.2f   (x%.2f)\n",
                args.render_every, r.update_first, r.update_last,
                r.update_first > 0 ? r.update_last / r.update_first : 0.0);
}

void write_json(const Args& args, const SoakResult& r) {
    JsonWriter j;
    j.begin_object();
    j.value("minutes", args.minutes).value("frames", r.frames).value("drawn", r.drawn).value("wall_s", r.wall_s);
    j.begin_object("memory_mib");
    j.value("start_rss", r.start_memory.rss_mib).value("warm_rss", r.warm_memory.rss_mib)
        .value("warm_peak", r.warm_memory.peak_mib).value("end_rss", r.end_memory.rss_mib)
        .value("end_peak", r.end_memory.peak_mib).value("rss_growth", r.rss_growth())
        .value("peak_growth", r.peak_growth());
    j.end_object();
    j.begin_object("gl_objects");
    j.value("warm", r.warm_gl.total()).value("end", r.end_gl.total());
    j.end_object();
    j.value("nan_count", (long long)r.physics.nan_count).value("escaped", (long long)r.physics.escaped)
        .value("gl_errors", (long long)gl::error_count());
    j.begin_object("draw_ms");
    j.value("first_tenth", r.draw_first).value("last_tenth", r.draw_last);
    j.end_object();
    j.begin_object("update_ms");
    j.value("first_tenth", r.update_first).value("last_tenth", r.update_last);
    j.end_object();
    j.end_object();
    std::ofstream(args.json) << j.str() << "\n";
}

bool checks_pass(const Args& args, const SoakResult& r) {
    bool ok = true;
    auto check = [&](bool pass, const char* what) {
        if (!pass) std::fprintf(stderr, "tribbles-soak: FAIL: %s\n", what);
        ok = ok && pass;
    };
    // The peak is the measure: resident memory itself swings by ~15 MiB from
    // frame to frame (llvmpipe's scene buffers), so two samples of it say
    // little; a leak raises the peak.
    check(r.peak_growth() < args.max_rss_growth_mib, "peak memory (VmHWM) grew after warm-up");
    bool gl_flat = true;
    for (int k = 0; k < GlObjects::kKinds; ++k) gl_flat = gl_flat && r.end_gl.count[k] <= r.warm_gl.count[k];
    check(gl_flat, "GL objects grew after warm-up");
    check(r.physics.nan_count == 0 && r.nonfinite_bodies == 0, "non-finite physics");
    check(r.physics.escaped == 0, "tribbles escaped the room");
    check(gl::error_count() == 0, "GL errors");
    return ok;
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
    SoakScene scene;
    std::string error;
    if (!make_scene(args, argv[0], &scene, &error)) {
        std::fprintf(stderr, "tribbles-soak: %s\n", error.c_str());
        return error.rfind("unknown quality", 0) == 0 ? 2 : 1;
    }
    const SoakResult result = run_soak(args, scene);
    print_report(args, result);
    if (!args.json.empty()) write_json(args, result);
    return checks_pass(args, result) ? 0 : 1;
}
