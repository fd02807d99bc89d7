#include "app/panel_host.h"

#include <algorithm>
#include <cstdio>

namespace tribbles {

void PanelHost::init(Platform* platform, Settings* settings) {
    platform_ = platform;
    settings_ = settings;
}

void PanelHost::toggle() {
    if (!platform_) return;
    if (!tried_) {
        tried_ = true;
        std::string error;
        if (layer_.init(platform_, &error)) tunables_ = std::make_unique<TunableView>(settings_);
        else std::fprintf(stderr, "tribbles: no tweak panel: %s\n", error.empty() ? "this platform has none" : error.c_str());
    }
    if (!layer_.ready()) return;
    open_ = !open_;
    platform_->set_ui_active(open_);
}

void PanelHost::toggle_keys() { state_.keys_open = !state_.keys_open; }

void PanelHost::filter_input(InputFrame* input) const {
    if (!open_ || !layer_.wants_keyboard()) return;
    const bool f2 = input->was_pressed(Key::F2);
    input->pressed.clear();
    input->held.fill(false);
    if (f2) input->pressed.push_back(Key::F2);
}

PanelWork PanelHost::update(DemoWorld* world, const OverlayView& overlay) {
    PanelWork work;
    if (!open_) return work;
    PanelFigures f;
    f.overlay = &overlay;
    f.camera = world->camera().mode();
    f.beat = world->music().beat();
    f.bpm = world->music().has_track() ? world->music().track().bpm : 0;
    // Steps and awake tribbles of this frame, from the physics' running sums.
    const PhysicsStats& ps = world->physics().stats();
    f.physics_steps = ps.steps;
    f.steps_last_frame = int(ps.steps - std::min(last_steps_, ps.steps));
    if (f.steps_last_frame > 0)
        f.awake_tribbles = (ps.awake_sum - last_awake_sum_) / f.steps_last_frame * world->physics().tribble_count();
    last_steps_ = ps.steps;
    last_awake_sum_ = ps.awake_sum;
    f.history = &history_;
    f.keys = overlay.help_lines;
    f.key_count = overlay.help_count;
    f.renderer_status = renderer_status_;
    f.renderer_failed = renderer_failed_;

    tunables_->refresh(); // auto may have moved the preset and render.scale
    layer_.begin_frame();
    const PanelRequests asked = build_tweak_panel(f, tunables_.get(), &state_);
    layer_.end_frame();
    if (asked.switch_camera) world->request_camera_mode(asked.camera);
    work.next_tribble = asked.next_tribble;
    work.auto_quality = asked.auto_quality;
    // A slider being dragged changes the value every frame: rebuild once it is let go.
    if (!ImguiLayer::any_item_active()) {
        const TunableView::Pending p = tunables_->take_pending();
        work.rebuild_renderer = p.renderer;
        work.retune_world = p.world;
    }
    return work;
}

void PanelHost::draw() {
    if (!open_) return;
    PassClock clock(state_.time_passes);
    layer_.draw();
    panel_ms_ = clock.lap();
}

void PanelHost::record(double end_s, double frame_ms, const PassTimes& passes, const gl::GpuFrameResult& gpu) {
    if (!open_) return;
    if (gpu.valid) last_fragments_ = float(gpu.fragments); // counters arrive a few frames late
    FrameSample s;
    s.end_s = end_s;
    s.frame_ms = float(frame_ms);
    if (state_.time_passes) {
        s.shadow_ms = float(passes.shadow_ms);
        s.opaque_ms = float(passes.opaque_ms);
        s.fur_ms = float(passes.fur_ms);
        s.overlay_ms = float(passes.overlay_ms + panel_ms_);
    }
    s.fragments = last_fragments_;
    history_.add(s);
}

} // namespace tribbles
