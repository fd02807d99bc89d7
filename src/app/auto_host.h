// --quality auto and the render scale in the frame loop. Before the draw it
// says at what scale the scene is drawn (a scale below 1 goes through a
// ScaledTarget, upsampled to the window, the overlay drawn after at full
// size); after the frame it feeds the controller (demo/auto_quality.h) the
// frame's cost and, when the level changes, moves the preset and the scale
// in the settings (the app then rebuilds the renderer). The cost is the
// frame's wall-clock time in a window; headless it is modelled from the
// frame's fragment count and the clock is the virtual one, so a headless
// auto run is as deterministic as any other.
#pragma once
#include <optional>

#include "core/json_writer.h"
#include "demo/auto_quality.h"
#include "demo/tunables.h"
#include "gfx/gpu_counters.h"
#include "render/frame_view.h"
#include "render/renderer.h"
#include "render/scaled_scene.h"

namespace tribbles {

class AutoHost {
public:
    // Auto starts on (at level 0: high, full scale) when `on`; `headless`
    // picks the modelled cost.
    void init(bool on, bool headless, Settings* settings);
    bool on() const { return controller_.has_value(); }
    // The panel's quality combo: auto on (from level 0) or off (the preset the
    // panel set stays). True when the settings changed (rebuild the renderer).
    bool set_on(bool on);

    // Draws the frame's scene (and overlay) at the current scale (without
    // auto, raised to keep render.scale_min_height lines).
    void draw(Renderer& renderer, FrameView& view, RenderCounters* counters);
    // After the frame: true when a knob read at the renderer's build changed
    // (the preset, or the fur's meshes below half scale): rebuild it.
    bool add_frame(double frame_ms, double dt_s, const gl::GpuFrameResult& gpu);
    // What the overlay (and the panel) show.
    void fill_overlay(OverlayView* overlay) const;
    // The --stats "auto" section.
    void write_stats(JsonWriter& j) const;

private:
    bool apply_level(); // the controller's level into the settings

    Settings* settings_ = nullptr;
    bool headless_ = false;
    bool scale_pinned_ = false; // render.scale was --set
    std::optional<AutoQuality> controller_;
    AutoLevel start_{Quality::High, 1.0f};
    ScaledTarget target_;
    float drawn_scale_ = 1; // the last frame's (render.scale_min_height may have raised it)
};

} // namespace tribbles
