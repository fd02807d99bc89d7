// The frame loop: poll input -> advance the clock -> step the simulation at a
// fixed rate -> move the light and the camera -> draw -> present -> outputs. Update never
// draws and draw never updates: everything draw needs is in FrameView.
#include "app/app.h"

#include <sys/stat.h>

#include <cstdio>
#include <memory>

#include <glm/ext/matrix_clip_space.hpp>

#include "app/hopping_spheres.h"
#include "app/quit_signal.h"
#include "app/run_stats.h"
#include "camera/free_fly_camera.h"
#include "core/fixed_step_clock.h"
#include "core/image.h"
#include "gfx/gl_debug.h"
#include "light/light_path.h"
#include "platform/platform.h"
#include "render/renderer.h"

namespace tribbles {
namespace {

constexpr float kFovY = 1.0472f; // 60 degrees
constexpr float kNear = 0.05f, kFar = 100.0f;

LightPathDesc light_desc_from(const Settings& s) {
    LightPathDesc d;
    d.loops_per_minute = s.get("light.speed");
    d.pinned = s.get_bool("light.pin");
    d.pinned_azimuth_deg = s.get_float("light.azimuth");
    d.pinned_elevation_deg = s.get_float("light.elevation");
    return d;
}

struct App {
    App(const Options& o, const Settings& s, const DataPaths& p) : options(o), settings(s), paths(p) {}

    const Options& options;
    const Settings& settings;
    const DataPaths& paths;

    std::unique_ptr<Platform> platform;
    Room room;
    HoppingSpheres bodies;
    FreeFlyCamera camera;
    LightPath light;
    Renderer renderer;
    FixedStepClock clock{120, 16};
    InputFrame input;
    FrameView view;
    RunStats stats;
    RunInfo info;
    Image pixels;
    std::uint64_t frame = 0;
    double last_seconds = 0;

    bool init(std::string* error);
    void update(double dt);
    bool frame_outputs(bool last_frame, std::string* error);
    bool finish(std::string* error);
};

bool App::init(std::string* error) {
    PlatformDesc desc;
    desc.width = options.width;
    desc.height = options.height;
    desc.fullscreen = options.fullscreen;
    desc.debug_context = settings.get_bool("gl.debug");
    platform = options.headless ? create_headless_platform(desc, error) : create_window_platform(desc, error);
    if (!platform) return false;
    if (settings.get_bool("gl.debug")) gl::enable_debug_output();

    RendererDesc rd;
    rd.shader_dir = paths.shaders();
    rd.room = &room;
    rd.settings = &settings;
    rd.wait_for_counters = platform->headless();
    if (!renderer.init(rd, error)) return false;

    clock = FixedStepClock(settings.get("physics.hz"), settings.get_int("physics.max_steps"));
    bodies.init(options.seed, options.tribbles, room);
    view.bodies.reserve(std::size_t(options.tribbles));
    light.configure(light_desc_from(settings));

    info.width = options.width;
    info.height = options.height;
    info.seed = options.seed;
    info.quality = quality_name(settings.quality());
    info.renderer = renderer.gl_renderer();
    info.platform = platform->name();
    info.gpu_time = renderer.has_gpu_time();
    info.camera_modes = {camera_mode_name(options.camera)};
    info.sections.emplace_back("shadow", [this](JsonWriter& j) {
        const ShadowStats& s = renderer.shadow_stats();
        const double renders = s.renders ? double(s.renders) : 1.0;
        j.value("enabled", settings.get_bool("shadow.enabled"))
            .value("size", settings.get_int("shadow.size"))
            .value("pcf", settings.get_int("shadow.pcf"))
            .value("frames", (long long)s.frames)
            .value("renders", (long long)s.renders)
            .value("cached", (long long)s.cached)
            .value("nothing_visible", (long long)s.nothing_visible)
            .value("casters_drawn", s.casters_drawn / renders)
            .value("casters_culled", s.casters_culled / renders)
            .value("texel_mm", s.texel_mm / renders);
    });
    info.sections.emplace_back("light", [this](JsonWriter& j) {
        j.begin_array("direction");
        for (int i = 0; i < 3; ++i) j.value("", double(view.light_direction[i]));
        j.end_array();
        j.value("pinned", light.desc().pinned).value("loops_per_minute", light.desc().loops_per_minute);
    });
    last_seconds = platform->seconds();
    gl::drain_errors("initialisation");
    return true;
}

void App::update(double dt) {
    const int steps = clock.advance(dt);
    for (int i = 0; i < steps; ++i) bodies.step(clock.step_seconds());

    if (platform->mouse_captured() || platform->headless()) camera.update(fly_controls_from_input(input), dt);

    view.width = platform->width();
    view.height = platform->height();
    view.view = camera.view_matrix();
    const float aspect = view.height > 0 ? float(view.width) / float(view.height) : 1.0f;
    view.projection = glm::perspective(kFovY, aspect, kNear, kFar);
    view.eye = camera.position;
    view.time = clock.sim_time() + clock.alpha() * clock.step_seconds();
    const LightSample sun = light.at(view.time);
    view.light_direction = sun.direction;
    view.light_marker = sun.marker;
    view.light_color = sun.color;
    view.ambient_color = sun.ambient;
    view.beat = 0.0f;
    bodies.interpolate(clock.alpha(), &view.bodies);
}

bool App::frame_outputs(bool last_frame, std::string* error) {
    const bool record = !options.record_dir.empty();
    // A window's back buffer is gone after present, so a window reads every
    // frame when a screenshot is wanted; OSMesa's buffer stays, read at the end.
    const bool want_screenshot = !options.screenshot.empty() && (last_frame || !platform->headless());
    if (!record && !want_screenshot) return true;
    if (!platform->read_pixels(&pixels)) return true; // minimised: nothing to read
    if (record) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%06llu.png", (unsigned long long)frame);
        if (!write_png(options.record_dir + name, pixels, error)) return false;
        if (options.frames) std::fprintf(stderr, "\rrecording frame %llu/%llu", (unsigned long long)frame + 1,
                                         (unsigned long long)*options.frames);
        else std::fprintf(stderr, "\rrecording frame %llu", (unsigned long long)frame + 1);
        if (last_frame) std::fputc('\n', stderr);
    }
    return true;
}

bool App::finish(std::string* error) {
    if (!options.record_dir.empty() && frame > 0 && !options.frames) std::fputc('\n', stderr);
    if (!options.screenshot.empty()) {
        if (platform->headless()) platform->read_pixels(&pixels);
        if (pixels.empty()) {
            *error = "no frame was rendered, so there is no screenshot for " + options.screenshot;
            return false;
        }
        if (!write_png(options.screenshot, pixels, error)) return false;
    }
    if (!options.stats_path.empty()) {
        info.gl_errors = gl::error_count();
        for (int i = 0; i < 3; ++i) info.camera_position[i] = camera.position[i];
        info.camera_yaw = camera.yaw;
        info.camera_pitch = camera.pitch;
        if (!write_text_file(options.stats_path, stats.to_json(info), error)) return false;
    }
    return true;
}

} // namespace

int run_demo(const Options& options, const Settings& settings, const DataPaths& paths) {
    App app{options, settings, paths};
    std::string error;
    if (!app.init(&error)) {
        std::fprintf(stderr, "tribbles: %s\n", error.c_str());
        return 1;
    }
    install_quit_signal_handlers();
    bool failed = false;
    while (!options.frames || app.frame < *options.frames) {
        const double frame_start = app.platform->seconds();
        app.platform->poll(&app.input);
        if (app.input.close_requested || app.input.was_pressed(Key::Escape) || quit_signal_received()) break;
        if (app.input.was_pressed(Key::F)) app.platform->set_fullscreen(!app.platform->fullscreen());

        // Headless: exactly 1/fps per frame. Window: real elapsed time (the
        // clock caps catch-up after a stall).
        const double dt = app.platform->headless() ? 1.0 / options.fps : frame_start - app.last_seconds;
        app.last_seconds = frame_start;
        app.update(dt);

        if (app.view.width == 0 || app.view.height == 0) { // minimised: draw nothing
            app.platform->wait_events(0.1);
            continue;
        }
        RenderCounters counters;
        app.renderer.draw(app.view, &counters);
        gl::drain_errors("frame");
        const bool last = options.frames && app.frame + 1 == *options.frames;
        if (!app.frame_outputs(last, &error)) {
            failed = true;
            break;
        }
        app.platform->present();
        app.stats.add_gpu(app.renderer.collect_counters());
        app.stats.add_frame((app.platform->seconds() - frame_start) * 1000.0, counters);
        ++app.frame;
    }
    if (!failed && !app.finish(&error)) failed = true;
    if (failed) {
        std::fprintf(stderr, "tribbles: %s\n", error.c_str());
        return 1;
    }
    return 0;
}

} // namespace tribbles
