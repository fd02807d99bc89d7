// The frame loop: poll input -> advance the clock -> step the simulation at a
// fixed rate -> move the light and the camera -> draw (overlay last) ->
// outputs -> present. Update never draws and draw never updates: everything
// draw needs is in FrameView.
#include "app/app.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>

#include "app/controls.h"
#include "app/demo_world.h"
#include "app/panel_host.h"
#include "app/quit_signal.h"
#include "app/run_stats.h"
#include "core/image.h"
#include "gfx/gl_debug.h"
#include "platform/platform.h"
#include "render/renderer.h"

namespace tribbles {
namespace {

struct App {
    App(const Options& o, const Settings& s, const DataPaths& p)
        : options(o), settings(s), paths(p), world(demo_world_desc(o, p)) {}

    const Options& options;
    Settings settings; // a copy: the tweak panel changes it
    const DataPaths& paths;

    std::unique_ptr<Platform> platform;
    DemoWorld world;
    RendererDesc renderer_desc; // kept: the panel rebuilds the renderer from it
    Renderer renderer;
    PanelHost panel;            // F2; never created headless
    InputFrame input;
    FrameView view;
    RunStats stats;
    RunInfo info;
    Image pixels;
    std::uint64_t frame = 0;
    double last_seconds = 0;

    // Overlay: allowed by overlay.enabled (window) / overlay.headless; O
    // hides it, H or F1 shows the key help.
    bool overlay_allowed = false, overlay_on = true, help_on = false;
    FrameRateMeter frame_rate;
    bool screenshot_requested = false; // F12
    bool press_next_tribble = false;   // the panel's button, as N next frame

    bool init(std::string* error);
    void handle_keys();
    void update(double dt);
    void apply(const PanelWork& work);
    void rebuild_renderer();
    bool frame_outputs(bool last_frame, std::string* error);
    void save_key_screenshot();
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

    RendererDesc& rd = renderer_desc;
    rd.shader_dir = paths.shaders();
    rd.room = &world.room();
    rd.settings = &settings;
    rd.wait_for_counters = platform->headless();
    overlay_allowed = settings.get_bool(platform->headless() ? "overlay.headless" : "overlay.enabled");
    rd.overlay = overlay_allowed;
    if (!renderer.init(rd, error)) return false;
    // The world (and its music) starts once the renderer is ready: a broken
    // shader fails before any music is analysed or played.
    if (!world.init(settings, error)) return false;

    if (!platform->headless()) panel.init(platform.get(), &settings);

    view.bodies.reserve(std::size_t(world.body_count()));
    view.overlay.help_lines = kKeyHelp;
    view.overlay.help_count = kKeyHelpCount;

    info.width = options.width;
    info.height = options.height;
    info.seed = options.seed;
    info.quality = quality_name(settings.quality());
    info.renderer = renderer.gl_renderer();
    info.platform = platform->name();
    info.gpu_time = renderer.has_gpu_time();
    world.add_stats_sections(&info, &view);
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
    last_seconds = platform->seconds();
    gl::drain_errors("initialisation");
    return true;
}

// The demo's own keys (the camera rig reads M, N and the movement keys).
void App::handle_keys() {
    const AppActions a = app_actions_from_input(input);
    if (a.toggle_fullscreen) platform->set_fullscreen(!platform->fullscreen());
    if (a.toggle_mouse) platform->set_mouse_captured(!platform->mouse_captured());
    if (a.toggle_panel) panel.toggle();
    if (a.toggle_help && panel.open()) panel.toggle_keys(); // the panel lists the keys itself
    else if (a.toggle_help) help_on = !help_on;
    if (a.toggle_overlay) overlay_on = !overlay_on;
    if (a.screenshot) screenshot_requested = true;
}

void App::update(double dt) {
    world.update(dt, input, platform->width(), platform->height(), &view);

    OverlayView& o = view.overlay;
    o.visible = overlay_allowed && overlay_on && !panel.open(); // the panel shows all it shows
    o.help = help_on;
    o.frame_ms = frame_rate.ms;
    o.fps = frame_rate.fps;
    const CameraRig& camera = world.camera();
    o.camera_mode = camera_mode_name(camera.mode());
    o.follow_target = camera.mode() == CameraMode::Follow && camera.follow().has_target
                          ? int(camera.follow().target_id) : -1;
    o.tribbles = int(view.bodies.size());
    o.mouse_captured = platform->headless() || platform->mouse_captured();
    apply(panel.update(&world, o));
}

void App::apply(const PanelWork& work) {
    if (work.rebuild_renderer) rebuild_renderer();
    if (work.retune_world) world.retune(settings);
    press_next_tribble = work.next_tribble;
}

// Tunables the passes read at init (fur, culling, shadow pcf/enabled): a new
// renderer from the changed settings; the old one goes on if that fails.
void App::rebuild_renderer() {
    overlay_allowed = settings.get_bool("overlay.enabled"); // the panel lives only in a window
    renderer_desc.overlay = overlay_allowed;
    const double start = platform->seconds();
    Renderer fresh;
    std::string error;
    if (fresh.init(renderer_desc, &error)) {
        renderer = std::move(fresh);
        char note[64];
        std::snprintf(note, sizeof note, "renderer rebuilt in %.0f ms", (platform->seconds() - start) * 1000.0);
        panel.set_renderer_status(note, false);
    } else {
        panel.set_renderer_status("rebuild failed, the old renderer goes on: " + error, true);
    }
    gl::drain_errors("renderer rebuild");
}

// F12: the frame just drawn (with its overlay), under a fresh name in the
// current folder. A failure is reported and the demo goes on.
void App::save_key_screenshot() {
    screenshot_requested = false;
    Image shot;
    std::string error;
    const std::string path = unused_screenshot_path(".", std::time(nullptr));
    if (!platform->read_pixels(&shot)) return;
    if (write_png(path, shot, &error)) std::fprintf(stderr, "tribbles: screenshot saved to %s\n", path.c_str());
    else std::fprintf(stderr, "tribbles: %s\n", error.c_str());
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
        const CameraRig& camera = world.camera();
        const CameraPose pose = camera.pose();
        for (int i = 0; i < 3; ++i) info.camera_position[i] = pose.position[i];
        info.camera_yaw = pose.yaw;
        info.camera_pitch = pose.pitch;
        info.camera_modes.clear();
        for (CameraMode m : camera.modes_visited()) info.camera_modes.push_back(camera_mode_name(m));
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
        app.panel.filter_input(&app.input);
        if (app.press_next_tribble) app.input.pressed.push_back(Key::N);
        if (app_actions_from_input(app.input).quit || quit_signal_received()) break;
        app.handle_keys();

        // Headless: exactly 1/fps per frame. Window: real elapsed time (the
        // clock caps catch-up after a stall).
        const double since_last = frame_start - app.last_seconds;
        const double dt = app.platform->headless() ? 1.0 / options.fps : since_last;
        app.last_seconds = frame_start;
        app.update(dt);
        if (app.world.music_finished()) break; // music.loop=0: the demo ends with the track

        if (app.view.width == 0 || app.view.height == 0) { // minimised: draw nothing
            app.platform->wait_events(0.1);
            continue;
        }
        RenderCounters counters;
        app.renderer.set_pass_timing(app.panel.times_passes());
        app.renderer.draw(app.view, &counters);
        app.panel.draw(); // after the scene, before outputs: F12 shows it
        gl::drain_errors("frame");
        const bool last = options.frames && app.frame + 1 == *options.frames;
        if (!app.frame_outputs(last, &error)) {
            failed = true;
            break;
        }
        if (app.screenshot_requested) app.save_key_screenshot();
        app.platform->present();
        const gl::GpuFrameResult gpu = app.renderer.collect_counters();
        app.stats.add_gpu(gpu);
        const double frame_end = app.platform->seconds(), frame_seconds = frame_end - frame_start;
        app.stats.add_frame(frame_seconds * 1000.0, counters);
        app.panel.record(frame_end, frame_seconds * 1000.0, app.renderer.pass_times(), gpu);
        app.frame_rate.add(frame_seconds, since_last);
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
