#include "app/auto_host.h"

namespace tribbles {

void AutoHost::init(bool on, bool headless, Settings* settings) {
    settings_ = settings;
    headless_ = headless;
    scale_pinned_ = settings->entry_of(&settings->values().auto_quality.scale)->explicitly_set;
    set_on(on);
}

bool AutoHost::set_on(bool on) {
    if (!on) {
        controller_.reset();
        return false;
    }
    const AutoTunables& t = settings_->values().auto_quality;
    controller_.emplace(auto_ladder(t.min_scale, scale_pinned_ ? std::optional<float>(t.scale) : std::nullopt), t.fps);
    start_ = controller_->current();
    return apply_level();
}

// Puts `level_value` (0: the preset's) into a knob not pinned by --set or
// the panel. True when the value changed.
static bool set_level_knob(Settings* settings, const Settings::Entry& e, float level_value, Quality preset) {
    if (e.explicitly_set) return false;
    const double before = settings->value(e);
    settings->override_value(e, level_value > 0 ? double(level_value) : e.desc.by_quality[int(preset)]);
    return settings->value(e) != before;
}

bool AutoHost::apply_level() {
    const AutoLevel& l = controller_->current();
    const bool preset_changed = l.preset != settings_->quality();
    // apply_quality keeps what --set pinned and puts every other knob at the
    // preset, render.scale included: the level's own knobs go in after it.
    if (preset_changed) settings_->apply_quality(l.preset);
    Tunables& t = settings_->values();
    // --set or the panel may pin the scale (then auto moves only the preset).
    const Settings::Entry& scale = *settings_->entry_of(&t.auto_quality.scale);
    if (!scale.explicitly_set) settings_->override_value(scale, l.scale);
    set_level_knob(settings_, *settings_->entry_of(&t.shadow.texels_per_pixel), l.shadow_texels_per_pixel,
                   l.preset); // read per frame
    // The fur's meshes are chosen at the renderer's build: a change rebuilds it.
    const bool fur_changed =
        set_level_knob(settings_, *settings_->entry_of(&t.fur.mesh_error_px), l.fur_mesh_error_px, l.preset);
    return preset_changed || fur_changed;
}

void AutoHost::draw(Renderer& renderer, FrameView& view, RenderCounters* counters) {
    // Auto's levels are its own scales; without it render.scale keeps the
    // scene at render.scale_min_height lines or more.
    const AutoTunables& t = settings_->values().auto_quality;
    drawn_scale_ = on() ? t.scale : scene_scale(view.height, t.scale, t.scale_min_height);
    if (draw_scene_scaled(renderer, target_, view, drawn_scale_, counters)) renderer.draw_overlay(view, counters);
}

bool AutoHost::add_frame(double frame_ms, double dt_s, const gl::GpuFrameResult& gpu) {
    if (!controller_) return false;
    controller_->set_target_fps(settings_->values().auto_quality.fps);
    if (headless_) { // the model: fragments at auto.headless_fill million per second
        if (!gpu.valid) return false;
        frame_ms = gpu.fragments / (double(settings_->values().auto_quality.headless_fill) * 1000.0);
    }
    return controller_->add_frame(frame_ms, dt_s) && apply_level();
}

void AutoHost::fill_overlay(OverlayView* o) const {
    o->auto_quality = on();
    o->preset = quality_name(settings_->quality());
    o->render_scale = drawn_scale_;
}

void AutoHost::write_stats(JsonWriter& j) const {
    j.value("enabled", on()).value("scale", double(drawn_scale_)).value("preset", quality_name(settings_->quality()));
    if (!controller_) return;
    const AutoQuality::Report& r = controller_->report();
    j.value("cost", headless_ ? "fragments" : "wall_clock")
        .value("target_fps", controller_->target_fps())
        .value("levels", controller_->level_count())
        .value("level", controller_->level())
        .value("start_preset", quality_name(start_.preset))
        .value("start_scale", double(start_.scale))
        .value("min_scale", double(r.min_scale_used))
        .value("changes", r.changes)
        .value("downs", r.downs)
        .value("ups", r.ups)
        .value("start_ms", r.start_ms)
        .value("final_ms", r.final_ms);
    j.begin_object("seconds_at");
    for (int q = 0; q < kQualityCount; ++q) j.value(quality_name(Quality(q)), r.seconds_at[std::size_t(q)]);
    j.end_object();
}

} // namespace tribbles
