#include "render/renderer.h"

#include <cmath>

#include <glm/common.hpp>

#include "render/core_coat.h"
#include "render/shadow_receiver.h"

namespace tribbles {

// Background seen above the walls: a dusky blue, in display (sRGB) values.
constexpr float kClearColor[3] = {0.10f, 0.12f, 0.16f};

bool Renderer::init(const RendererDesc& desc, std::string* error) {
    const GLubyte* name = glGetString(GL_RENDERER);
    renderer_name_ = name ? reinterpret_cast<const char*>(name) : "unknown";
    wait_for_counters_ = desc.wait_for_counters;
    frame_uniforms_.init();
    counters_.init(gl::current_timer_trust());
    shadow_tunables_ = desc.shadow;
    cores_first_ = desc.render.cores_first;
    float_color_ = desc.render.float_color;
    std::vector<std::string> receiver = shadow_receiver_defines(desc.shadow.enabled, desc.shadow.pcf);
    shadow_term_ = desc.shadow_term;
    if (shadow_term_) receiver.push_back("OUTPUT_SHADOW_TERM 1");
    coverage_.set_enabled(desc.mark_coverage);
    // The footprints mark the stencil, which the coverage marks and the
    // shadow term's frame need for themselves.
    const bool footprints = desc.render.floor_footprints && desc.shadow.enabled && !desc.mark_coverage && !shadow_term_;
    const bool floor_tiles = desc.render.floor_shadow_tiles && desc.shadow.enabled;
    if (!room_.init({desc.shader_dir, desc.room, receiver, desc.render.room_shadow_reach, footprints, floor_tiles},
                    error))
        return false;
    FurPassDesc fur;
    fur.shader_dir = desc.shader_dir;
    fur.tunables = desc.fur;
    fur.cull = desc.render.cull;
    fur.receiver_defines = receiver;
    if (!fur_.init(fur, error)) return false;
    // Bodies are the fur's opaque cores.
    const bool under_coat = desc.render.core_coat && fur_coat_shadows_cores(desc.fur, desc.shadow);
    if (!bodies_.init({desc.shader_dir, desc.render.cull, fur.shape.core_fraction, receiver, under_coat}, error))
        return false;
    ShadowPassDesc shadow;
    shadow.room_bounds = Aabb{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (const Box& b : desc.room->boxes()) {
        shadow.room_bounds.min = glm::min(shadow.room_bounds.min, b.center - b.half_extents);
        shadow.room_bounds.max = glm::max(shadow.room_bounds.max, b.center + b.half_extents);
    }
    shadow.tunables = desc.shadow;
    if (!shadow_.init(shadow, error)) return false;
    if (!sky_.init({desc.shader_dir}, error)) return false;
    if (!marker_.init({desc.shader_dir}, error)) return false;
    if (desc.overlay && !overlay_.init({desc.shader_dir}, error)) return false;
    has_overlay_ = desc.overlay;
    return true;
}

void Renderer::draw(const FrameView& view, RenderCounters* counters) {
    PassClock clock(time_passes_);
    counters_.begin_frame();
    frame_uniforms_.upload(view);

    // Shadow map first: every caster draws itself depth-only from the light.
    if (shadow_.begin(view, shadow_tunables_)) {
        const gl::PassState& caster = shadow_.caster_state();
        const glm::mat4& light = shadow_.light_view_projection();
        if (shadow_.needs_static_casters()) { // else kept from an earlier frame
            room_.draw_depth(caster, light, counters);
            shadow_.static_casters_drawn();
        }
        int culled = 0;
        const int drawn = bodies_.draw_depth(view, caster, light, counters, &culled);
        fur_.draw_depth(view, caster, light, counters);
        shadow_.count_casters(drawn, culled);
        shadow_.end();
    }
    shadow_.bind_for_receivers();
    pass_times_.shadow_ms = clock.lap(&pass_cpu_times_.shadow_ms);
    counters_.mark(); // GPU timestamps at the same boundaries as the CPU laps

    // The main passes draw into the screen's framebuffer (0, or EGL's FBO), or
    // the float target copied there at the end; each starts from this state
    // (depth tested and written, no blending, back faces culled).
    const GLuint composed = float_color_ ? float_target_.framebuffer(view.width, view.height) : 0;
    const gl::PassState target =
        gl::target_state(composed ? composed : gl::screen_framebuffer(), view.width, view.height);
    gl::apply(target);
    if (shadow_term_) glClearColor(1, 1, 1, 1); // surfaces no shadow map lights read as lit
    else glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], 1.0f);
    glClearDepth(1.0);
    glClearStencil(0); // the room's floor footprints mark it (render/floor_footprints.h)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    coverage_.clear(target);
    // With coverage marks on, tribbles' fragments mark 1 and the rest 0.
    const gl::PassState tribble = coverage_.marking(target, true), other = coverage_.marking(target, false);

    // Bodies before the room: they stand in front of it, so the room's
    // fragments behind them fail the depth test instead of being shaded.
    if (cores_first_) bodies_.draw(view, tribble, counters);
    room_.draw(view, shadow_, shadow_tunables_, other, counters);
    if (!cores_first_) bodies_.draw(view, tribble, counters);
    if (!shadow_term_) {
        sky_.draw(other, counters); // where nothing opaque was drawn
        marker_.draw(view, other, counters);
    }
    pass_times_.opaque_ms = clock.lap(&pass_cpu_times_.opaque_ms);
    counters_.mark();
    // Fur last: it blends over everything opaque, and the depth test against
    // cores and room has already removed what they hide.
    fur_.draw(view, tribble, counters);
    pass_times_.fur_ms = clock.lap(&pass_cpu_times_.fur_ms);
    counters_.mark();
    if (has_overlay_ && view.overlay.visible) overlay_.draw(view, target, counters);
    if (composed) float_target_.resolve(gl::screen_framebuffer());
    pass_times_.overlay_ms = clock.lap(&pass_cpu_times_.overlay_ms);
    counters_.mark();

    counters_.end_frame();
}

void Renderer::draw_overlay(const FrameView& view, RenderCounters* counters) {
    if (has_overlay_ && view.overlay.visible)
        overlay_.draw(view, gl::target_state(gl::screen_framebuffer(), view.width, view.height), counters);
}

void Renderer::write_shadow_stats(JsonWriter& j) const {
    const ShadowStats& s = shadow_.stats();
    const double renders = s.renders ? double(s.renders) : 1.0;
    j.value("enabled", shadow_tunables_.enabled)
        .value("size", shadow_tunables_.size)
        .value("pcf", shadow_tunables_.pcf)
        .value("frames", (long long)s.frames)
        .value("renders", (long long)s.renders)
        .value("cached", (long long)s.cached)
        .value("nothing_visible", (long long)s.nothing_visible)
        .value("static_kept", (long long)s.static_kept)
        .value("map_size", shadow_.map_size())
        .value("casters_drawn", s.casters_drawn / renders)
        .value("casters_culled", s.casters_culled / renders)
        .value("texel_mm", s.texel_mm / renders);
}

void Renderer::read_coverage(int width, int height, std::vector<std::uint8_t>* out) const {
    if (float_color_) float_target_.bind_for_reading(); // the marks are in its stencil
    coverage_.read(width, height, out);
    if (float_color_) glBindFramebuffer(GL_FRAMEBUFFER, gl::screen_framebuffer());
}

gl::GpuFrameResult Renderer::collect_counters() { return counters_.collect(wait_for_counters_); }

} // namespace tribbles
