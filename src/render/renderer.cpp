#include "render/renderer.h"

#include <cmath>

#include <glm/common.hpp>

#include "core/settings.h"
#include "render/shadow_receiver.h"

namespace tribbles {

// Background seen above the walls: a dusky blue, in display (sRGB) values.
constexpr float kClearColor[3] = {0.10f, 0.12f, 0.16f};

bool Renderer::init(const RendererDesc& desc, std::string* error) {
    const GLubyte* name = glGetString(GL_RENDERER);
    renderer_name_ = name ? reinterpret_cast<const char*>(name) : "unknown";
    wait_for_counters_ = desc.wait_for_counters;
    frame_uniforms_.init();
    const bool software = renderer_name_.find("llvmpipe") != std::string::npos ||
                          renderer_name_.find("softpipe") != std::string::npos;
    counters_.init(software);
    settings_ = desc.settings;
    cores_first_ = settings_->get_bool("render.cores_first");
    const ShadowSettings shadow = read_shadow_settings(*settings_);
    std::vector<std::string> receiver = shadow_receiver_defines(shadow.enabled, shadow.pcf);
    shadow_term_ = desc.shadow_term;
    if (shadow_term_) receiver.push_back("OUTPUT_SHADOW_TERM 1");
    coverage_.set_enabled(desc.mark_coverage);
    if (!room_.init(desc.shader_dir, *desc.room, receiver, error)) return false;
    FurPassDesc fur = fur_pass_desc_from(*desc.settings, desc.shader_dir);
    fur.receiver_defines = receiver;
    if (!fur_.init(fur, error)) return false;
    // Bodies are the fur's opaque cores.
    if (!bodies_.init(desc.shader_dir, fur.cull, fur.shape.core_fraction, receiver, error)) return false;
    Aabb room_bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (const Box& b : desc.room->boxes()) {
        room_bounds.min = glm::min(room_bounds.min, b.center - b.half_extents);
        room_bounds.max = glm::max(room_bounds.max, b.center + b.half_extents);
    }
    if (!shadow_.init(room_bounds, shadow, error)) return false;
    if (!sky_.init(desc.shader_dir, error)) return false;
    if (!marker_.init(desc.shader_dir, error)) return false;
    if (desc.overlay && !overlay_.init(desc.shader_dir, error)) return false;
    has_overlay_ = desc.overlay;
    return true;
}

void Renderer::draw(const FrameView& view, RenderCounters* counters) {
    PassClock clock(time_passes_);
    counters_.begin_frame();
    frame_uniforms_.upload(view);

    // Shadow map first: every caster draws itself depth-only from the light.
    if (shadow_.begin(view, read_shadow_settings(*settings_))) {
        const glm::mat4& light = shadow_.light_view_projection();
        int culled = 0;
        const int drawn = bodies_.draw_depth(view, light, counters, &culled);
        room_.draw_depth(light, counters);
        fur_.draw_depth(view, light, counters);
        shadow_.count_casters(drawn, culled);
        shadow_.end();
    }
    shadow_.bind_for_receivers();
    pass_times_.shadow_ms = clock.lap();

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, view.width, view.height);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    if (shadow_term_) glClearColor(1, 1, 1, 1);
    else glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    coverage_.begin();

    // Bodies before the room: they stand in front of it, so the room's
    // fragments behind them fail the depth test instead of being shaded.
    coverage_.mark(true);
    if (cores_first_) bodies_.draw(view, counters);
    coverage_.mark(false);
    room_.draw(counters);
    coverage_.mark(true);
    if (!cores_first_) bodies_.draw(view, counters);
    coverage_.mark(false);
    if (!shadow_term_) {
        sky_.draw(counters); // where nothing opaque was drawn
        marker_.draw(view, counters);
    }
    pass_times_.opaque_ms = clock.lap();
    // Fur last: it blends over everything opaque, and the depth test against
    // cores and room has already removed what they hide.
    coverage_.mark(true);
    fur_.prepare(view);
    fur_.draw(counters);
    coverage_.end();
    pass_times_.fur_ms = clock.lap();
    if (has_overlay_ && view.overlay.visible) overlay_.draw(view, counters);
    pass_times_.overlay_ms = clock.lap();

    counters_.end_frame();
}

gl::GpuFrameResult Renderer::collect_counters() { return counters_.collect(wait_for_counters_); }

} // namespace tribbles
