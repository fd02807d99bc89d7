// The shadow-map pass: an FBO with a depth texture, rendered from the
// directional light before the main pass. The light's orthographic frustum
// is fitted to the frame (light/shadow_frustum.h); casters plug in with a
// depth-only draw given the light's view-projection, between begin() and
// end(). Receivers read the map through shaders/shadow.glsl.
//
//   if (shadow.begin(view, tunables)) {
//       const gl::PassState& caster = shadow.caster_state();
//       if (shadow.needs_static_casters()) {
//           room.draw_depth(caster, shadow.light_view_projection(), counters);
//           shadow.static_casters_drawn();
//       }
//       bodies.draw_depth(view, caster, shadow.light_view_projection(), counters, &culled);
//       shadow.end();
//   }
//   shadow.bind_for_receivers();
//
// Skips: with shadow.enabled=0 at init nothing is fitted, allocated or drawn
// and receivers are built without the lookup (shadow_receiver.h); switched
// off later, the pass is skipped and receivers see full light; when the
// camera sees nothing there is nothing to render; with shadow.cache=1 the
// map is kept when the fitted frustum, the bias and every caster are exactly
// as they were last frame; with shadow.static_cache=1 the static casters'
// depth (the walls) is kept while the light's view-projection, the bias and
// the size are (light/static_depth_key.h), and each frame starts from a
// copy of it, so only the moving casters are drawn. The map's size follows
// the view (light/shadow_map_size.h, shadow.texels_per_pixel). The size, the
// biases and the caches are read every frame; shadow.pcf is compiled into
// the receivers at init.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "light/shadow_frustum.h"
#include "light/static_depth_key.h"
#include "render/frame_view.h"
#include "render/render_tunables.h"

namespace tribbles {

// Run totals for --stats.
struct ShadowStats {
    std::uint64_t frames = 0;          // frames with shadows on
    std::uint64_t renders = 0;         // of those, frames the map was drawn
    std::uint64_t cached = 0;          // ... kept from the frame before
    std::uint64_t nothing_visible = 0; // ... skipped: no receiver in view
    std::uint64_t static_kept = 0;     // renders that started from the kept static depth
    double casters_drawn = 0, casters_culled = 0; // bodies, summed over renders
    double texel_mm = 0;               // shadow texel size, summed over renders
};

struct ShadowPassDesc {
    Aabb room_bounds{};          // what receives shadows (the frustum fit's bounds)
    ShadowTunables tunables;     // enabled, size at init; the rest per frame (begin)
    float caster_margin = 0.15f; // radius added to every body for fitting and culling: hair reaches beyond the core
};

class ShadowPass {
public:
    // Allocates the map (when enabled) and checks the FBO.
    bool init(const ShadowPassDesc& desc, std::string* error);
    // Fits the frustum; true when the map is to be drawn this frame: it is
    // then cleared, and casters draw with caster_state().
    bool begin(const FrameView& view, const ShadowTunables& tunables);
    // Into the map, depth only (no colour), depth tested and written, back
    // faces culled, depth pushed back by the slope and constant biases.
    const gl::PassState& caster_state() const { return caster_state_; }
    // The static casters (the room) are to be drawn first this frame, and
    // static_casters_drawn() called after them; false: the map already
    // holds their depth, kept from an earlier frame.
    bool needs_static_casters() const { return !static_restored_; }
    void static_casters_drawn();
    void end();
    // Casters report what they drew and skipped into the stats.
    void count_casters(int drawn, int culled);
    const glm::mat4& light_view_projection() const { return frustum_.view_projection; }
    const ShadowFrustum& frustum() const { return frustum_; }
    // Fills the Shadow block and binds the map for the main pass.
    void bind_for_receivers();
    const ShadowStats& stats() const { return stats_; }
    int map_size() const { return map_size_; }
    // Tests: the map's texels, row by row from the bottom (empty without one).
    void read_map(std::vector<std::uint16_t>* out) const;
    // Benchmark only: read `lender`'s map, drawn earlier in the same frame
    // for the same view, instead of drawing one (it must have the same
    // caster settings and outlive this pass).
    void borrow(const ShadowPass* lender) { lender_ = lender; }

private:
    bool ensure_map(int size, std::string* error);
    void start_map(); // the static depth kept, or a cleared map
    bool unchanged_since_last_render(const FrameView& view);

    gl::Framebuffer fbo_;
    gl::Texture depth_;
    gl::Buffer uniforms_;
    int map_size_ = 0;
    ShadowPassDesc desc_;
    ShadowTunables settings_;       // this frame's
    gl::PassState caster_state_;
    ShadowFrustum frustum_;
    std::vector<glm::vec4> spheres_;  // reused: bodies as fitting spheres
    std::vector<float> key_, last_key_; // reused: what the last rendered map depended on
    bool have_map_ = false;           // the texture holds a map drawn for last_key_
    bool receivers_have_shadows_ = true; // receivers were built with the lookup
    gl::Texture static_depth_;        // the walls' depth for static_key_ (shadow.static_cache)
    StaticDepthKey static_key_;
    bool static_valid_ = false;       // static_depth_ holds the depth of static_key_
    bool static_restored_ = false;    // this frame's map started from it
    bool static_copy_wanted_ = false; // the frustum repeated: keep the walls drawn this frame
    ShadowStats stats_;
    const ShadowPass* lender_ = nullptr;
};

} // namespace tribbles
