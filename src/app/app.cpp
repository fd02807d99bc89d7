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
#include <vector>

#include "app/auto_host.h"
#include "app/controls.h"
#include "app/overlay_figures.h"
#include "app/panel_host.h"
#include "demo/demo_world.h"
#include "app/quit_signal.h"
#include "core/cpu_clock.h"
#include "demo/run_stats.h"
#include "core/image.h"
#include "gfx/gl_debug.h"
#include "platform/platform.h"
#include "record/recorder.h"
#include "render/renderer.h"
#include "ui/tunable_view.h"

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
    Renderer renderer;
    // Renderers set aside by a rebuild, each with the settings it was built
    // from: auto stepping back to a preset swaps one in instead of
    // compiling its shaders again (~0.3 s on llvmpipe).
    struct SpareRenderer {
        std::vector<double> key;
        Renderer renderer;
    };
    std::vector<double> renderer_key; // the settings `renderer` was built from
    std::vector<SpareRenderer> spare_renderers;
    PanelHost panel;            // F2; never created headless
    AutoHost auto_quality;      // --quality auto and the render scale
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
    record::Recorder recorder;          // --record from the first frame, or F9
    bool recording_from_key = false;    // F9's recording: a failure stops it, not the demo
    bool press_next_tribble = false;   // the panel's button, as N next frame

    bool init(std::string* error);
    void handle_keys();
    void update(double dt);
    void apply(const PanelWork& work);
    RendererDesc renderer_desc_now();
    std::vector<double> settings_key() const;
    void rebuild_renderer();
    bool frame_outputs(bool last_frame, std::string* error);
    void save_key_screenshot();
    record::RecordDesc record_desc(const std::string& target) const;
    void toggle_key_recording();
    bool finish(std::string* error);
};

bool App::init(std::string* error) {
    PlatformDesc desc;
    desc.width = options.width;
    desc.height = options.height;
    desc.fullscreen = options.fullscreen;
    const Tunables& t = settings.values();
    desc.debug_context = t.gl.debug;
    desc.headless_api = options.headless_api;
    platform = options.headless ? create_headless_platform(desc, error) : create_window_platform(desc, error);
    if (!platform) return false;
    if (t.gl.debug) gl::enable_debug_output();

    auto_quality.init(auto_quality_on(options), platform->headless(), &settings);
    if (!renderer.init(renderer_desc_now(), error)) return false;
    renderer_key = settings_key();
    // The world (and its music) starts once the renderer is ready: a broken
    // shader fails before any music is analysed or played.
    if (!world.init(t, error)) return false;

    if (!platform->headless()) panel.init(platform.get(), &settings);

    view.bodies.reserve(std::size_t(world.body_count()));
    view.overlay.help_lines = kKeyHelp;
    view.overlay.help_count = kKeyHelpCount;

    info.width = options.width;
    info.height = options.height;
    info.seed = options.seed;
    info.renderer = renderer.gl_renderer();
    info.platform = platform->name();
    info.context = platform->describe();
    info.gpu_time = renderer.has_gpu_time();
    info.gpu_time_reason = renderer.gpu_time_reason();
    world.add_stats_sections(&info, &view);
    info.sections.emplace_back("shadow", [this](JsonWriter& j) { renderer.write_shadow_stats(j); });
    info.sections.emplace_back("auto", [this](JsonWriter& j) { auto_quality.write_stats(j); });
    info.sections.emplace_back("record", [this](JsonWriter& j) { recorder.write_stats(j); });
    last_seconds = platform->seconds();
    gl::drain_errors("initialisation");
    return options.record_path.empty() || recorder.start(record_desc(options.record_path), last_seconds, error);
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
    if (a.toggle_recording) toggle_key_recording();
}

// What a recording starting now gets: the framebuffer's size, --fps, and
// the music from the position heard now (the demo clock's start headless).
record::RecordDesc App::record_desc(const std::string& target) const {
    record::RecordDesc d;
    d.target = target;
    d.target_is_folder = is_directory(target);
    d.frames = {platform->width(), platform->height(), options.fps};
    if (target == options.record_path) d.total_frames = options.frames;
    d.real_time = !platform->headless();
    const audio::Music& music = world.music();
    if (music.has_track()) d.music = {demo_world_desc(options, paths).music_path, music.track_seconds(),
                                      settings.values().music.loop};
    d.silent_reason = options.no_music ? "--no-music" : "no music track could be read";
    return d;
}

// F9: a video under a fresh name in the current folder, until F9 again.
void App::toggle_key_recording() {
    std::string error;
    if (recorder.active()) {
        if (recorder.stop(&error)) std::fprintf(stderr, "tribbles: video saved to %s\n", recorder.path().c_str());
        else std::fprintf(stderr, "tribbles: %s\n", error.c_str());
        return;
    }
    const std::string path = unused_screenshot_path(".", std::time(nullptr), ".mp4");
    recording_from_key = recorder.start(record_desc(path), platform->seconds(), &error);
    if (recording_from_key) std::fprintf(stderr, "tribbles: recording to %s (F9 stops)\n", path.c_str());
    else std::fprintf(stderr, "tribbles: %s\n", error.c_str());
}

void App::update(double dt) {
    world.update(dt, input, platform->width(), platform->height(), &view);

    OverlayView& o = view.overlay;
    o.visible = overlay_allowed && overlay_on && !panel.open(); // the panel shows all it shows
    o.help = help_on;
    o.frame_ms = frame_rate.ms;
    o.fps = frame_rate.fps;
    fill_overlay_world(world, &o);
    o.mouse_captured = platform->headless() || platform->mouse_captured();
    auto_quality.fill_overlay(&o);
    apply(panel.update(&world, o));
}

void App::apply(const PanelWork& work) {
    const bool auto_moved = work.auto_quality >= 0 && auto_quality.set_on(work.auto_quality == 1);
    if (work.rebuild_renderer || auto_moved) rebuild_renderer();
    if (work.retune_world) world.retune(settings.values());
    press_next_tribble = work.next_tribble;
}

// The renderer the settings ask for now (sets overlay_allowed).
RendererDesc App::renderer_desc_now() {
    const Tunables& t = settings.values();
    RendererDesc rd = renderer_desc(t, paths.shaders(), world.room());
    rd.wait_for_counters = platform->headless();
    overlay_allowed = platform->headless() ? t.render.overlay_headless : t.render.overlay;
    rd.overlay = overlay_allowed;
    return rd;
}

// The values a renderer takes at its build (the rest are read per frame).
std::vector<double> App::settings_key() const {
    std::vector<double> key;
    for (const Settings::Entry& e : settings.entries())
        if (tunable_effect(e.desc.name) == TunableEffect::Renderer) key.push_back(settings.value(e));
    return key;
}

// Tunables the passes read at init (fur, culling, shadow pcf/enabled): a new
// renderer from the changed settings (the panel, or auto's preset), or one
// set aside earlier from the same settings; the old one goes on if that fails.
void App::rebuild_renderer() {
    const RendererDesc rd = renderer_desc_now(); // also sets overlay_allowed
    std::vector<double> key = settings_key();
    auto spare = std::find_if(spare_renderers.begin(), spare_renderers.end(),
                              [&](const SpareRenderer& r) { return r.key == key; });
    if (spare != spare_renderers.end()) { // built before from these settings
        std::swap(renderer, spare->renderer);
        std::swap(renderer_key, spare->key);
        panel.set_renderer_status("renderer kept from before", false);
        return;
    }
    const double start = platform->seconds();
    Renderer fresh;
    std::string error;
    if (fresh.init(rd, &error)) {
        if (spare_renderers.size() >= std::size_t(kQualityCount)) spare_renderers.erase(spare_renderers.begin());
        spare_renderers.push_back({std::move(renderer_key), std::move(renderer)});
        renderer = std::move(fresh);
        renderer_key = std::move(key);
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
    const bool record = recorder.active();
    // A window's back buffer is gone after present, so a window reads every
    // frame when a screenshot is wanted; OSMesa's buffer stays, read at the end.
    const bool want_screenshot = !options.screenshot.empty() && (last_frame || !platform->headless());
    if (!record && !want_screenshot) return true;
    if (!platform->read_pixels(&pixels)) return true; // minimised: nothing to read
    if (record && !recorder.add_frame(pixels, platform->seconds(), error)) {
        if (!recording_from_key) return false;
        std::fprintf(stderr, "tribbles: %s; the recording stopped\n", error->c_str());
    }
    return true;
}

bool App::finish(std::string* error) {
    if (!recorder.stop(error)) return false; // the video's trailer: playable after Esc or SIGTERM too
    if (!options.screenshot.empty()) {
        if (platform->headless()) platform->read_pixels(&pixels);
        if (pixels.empty()) {
            *error = "no frame was rendered, so there is no screenshot for " + options.screenshot;
            return false;
        }
        if (!write_png(options.screenshot, pixels, error)) return false;
    }
    if (!options.stats_path.empty()) {
        info.quality = auto_quality.on() ? "auto" : quality_name(settings.quality()); // the panel may change it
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

int run_demo(const Options& options, const Settings& start_settings, const DataPaths& paths) {
    App app{options, start_settings, paths}; // the loop reads app.settings: auto and the panel change it
    std::string error;
    if (!app.init(&error)) {
        std::fprintf(stderr, "tribbles: %s\n", error.c_str());
        return 1;
    }
    install_quit_signal_handlers();
    bool failed = false;
    while (!options.frames || app.frame < *options.frames) {
        const double frame_start = app.platform->seconds();
        const double cpu_start = process_cpu_ms(), main_cpu_start = thread_cpu_ms();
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
        // The app's own copy: auto's levels and the panel change shadow.* while running.
        app.renderer.set_shadow(app.settings.values().shadow);
        app.renderer.set_pass_timing(app.panel.times_passes());
        app.auto_quality.draw(app.renderer, app.view, &counters);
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
        app.stats.add_cpu(process_cpu_ms() - cpu_start, thread_cpu_ms() - main_cpu_start);
        app.panel.record(frame_end, frame_seconds * 1000.0, app.renderer.pass_times(), gpu);
        app.frame_rate.add(frame_seconds, since_last);
        if (app.auto_quality.add_frame(frame_seconds * 1000.0, dt, gpu)) app.rebuild_renderer(); // auto moved a build knob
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
