// Draws one frame: the shadow map from the light (room, bodies and fur cast),
// then clears and draws the main passes in order (opaque bodies, room, sky,
// light marker, fur shells), inside a pair of GPU counter queries, and the
// overlay last. Each pass owns its GL objects and applies its own
// gl::PassState at its start (gfx/pass_state.h).
#pragma once
#include <string>

#include "core/json_writer.h"
#include "gfx/gpu_counters.h"
#include "render/body_pass.h"
#include "render/coverage_pass.h"
#include "render/float_target.h"
#include "render/frame_uniforms.h"
#include "render/overlay_pass.h"
#include "render/pass_times.h"
#include "render/render_tunables.h"
#include "render/fur_pass.h"
#include "render/light_marker_pass.h"
#include "render/room_pass.h"
#include "render/shadow_pass.h"
#include "render/sky_pass.h"
#include "scene/room.h"

namespace tribbles {

struct RendererDesc {
    std::string shader_dir;
    const Room* room = nullptr;
    FurTunables fur;
    ShadowTunables shadow;   // enabled, size and pcf shape the init; the rest are per frame (set_shadow)
    RenderTunables render;
    bool wait_for_counters = false; // headless: read GPU counters every frame
    bool overlay = false;           // build the overlay pass (it may be shown)
    // Benchmark only: mark the pixels tribbles cover (render/coverage_pass.h);
    // or draw the shadow term instead of colours (grey: 1 lit, 0 in shadow,
    // white where no surface takes light from the shadow map).
    bool mark_coverage = false;
    bool shadow_term = false;
};

class Renderer {
public:
    bool init(const RendererDesc& desc, std::string* error);
    // The shadow knobs from the next frame on (benchmark rows, a tweak panel).
    void set_shadow(const ShadowTunables& shadow) { shadow_tunables_ = shadow; }
    void draw(const FrameView& view, RenderCounters* counters);
    // The overlay alone, over what the screen's framebuffer holds: after a
    // scene drawn at a render scale (overlay hidden) was upsampled to it.
    void draw_overlay(const FrameView& view, RenderCounters* counters);
    // GPU counters of a finished frame (possibly a few frames old).
    gl::GpuFrameResult collect_counters();
    const char* gl_renderer() const { return renderer_name_.c_str(); }
    bool has_gpu_time() const { return counters_.has_gpu_time(); }
    const std::string& gpu_time_reason() const { return counters_.timer_reason(); } // why none
    const ShadowStats& shadow_stats() const { return shadow_.stats(); }
    // The --stats "shadow" section.
    void write_shadow_stats(JsonWriter& j) const;
    // Benchmark only: draw with `lender`'s shadow map of the same frame,
    // drawn just before (ShadowPass::borrow).
    void borrow_shadow_map(const Renderer* lender) { shadow_.borrow(&lender->shadow_); }
    void read_shadow_map(std::vector<std::uint16_t>* out) const { shadow_.read_map(out); } // tests
    const ShadowFrustum& shadow_frustum() const { return shadow_.frustum(); } // last fitted
    // Benchmark only: time every pass of the next frames (costs a glFinish each).
    void set_pass_timing(bool on) { time_passes_ = on; }
    const PassTimes& pass_times() const { return pass_times_; } // of the last frame
    const PassTimes& pass_cpu_times() const { return pass_cpu_times_; } // the same, this thread's CPU time
    // The coverage marks of the frame just drawn (mark_coverage), top row first.
    void read_coverage(int width, int height, std::vector<std::uint8_t>* out) const;

private:
    FrameUniforms frame_uniforms_;
    RoomPass room_;
    BodyPass bodies_;
    FurPass fur_;
    OverlayPass overlay_;
    bool has_overlay_ = false;
    ShadowPass shadow_;
    SkyPass sky_;
    LightMarkerPass marker_;
    ShadowTunables shadow_tunables_;
    gl::GpuCounters counters_;
    std::string renderer_name_;
    bool wait_for_counters_ = false;
    bool cores_first_ = true; // render.cores_first
    bool float_color_ = false; // render.float_color
    FloatColorTarget float_target_;
    bool time_passes_ = false;
    bool shadow_term_ = false;
    CoverageMarks coverage_;
    PassTimes pass_times_, pass_cpu_times_;
};

} // namespace tribbles
