// The tweak panel in the frame loop (ui/tweak_panel.h draws it): F2 opens and
// closes it (window only: headless runs never create it, so their frames
// are unchanged); while open it frees the pointer, times the passes, keeps
// the last seconds of frames, and turns what the user changed into work for
// the app (rebuild the renderer, retune the world, switch the camera).
// Dear ImGui starts at the first F2, so a run that never opens the panel
// never touches it; closed, it costs one branch a frame.
#pragma once
#include <string>

#include "demo/demo_world.h"
#include "demo/tunables.h"
#include "gfx/gpu_counters.h"
#include "platform/platform.h"
#include "render/pass_times.h"
#include "ui/frame_history.h"
#include "ui/imgui_layer.h"
#include "ui/tunable_view.h"
#include "ui/tweak_panel.h"

namespace tribbles {

// What the panel asks the app to do after this frame's update.
struct PanelWork {
    bool rebuild_renderer = false; // a tunable the renderer reads at init changed
    bool retune_world = false;     // a light or camera tunable changed
    bool next_tribble = false;     // as if N were pressed next frame
    int auto_quality = -1;         // the quality combo: 1 auto on, 0 auto off, -1 unchanged
};

class PanelHost {
public:
    // A window's panel, on `settings` (headless runs do not call this).
    void init(Platform* platform, Settings* settings);
    bool open() const { return open_; }
    void toggle();      // F2: the first one starts Dear ImGui (a failure is said once on stderr)
    void toggle_keys(); // H or F1 while open: the panel's key list
    // While a panel field takes typing, the keys are not the demo's (F2 still is).
    void filter_input(InputFrame* input) const;
    // Update phase (no GL): this frame's figures into the panel's widgets.
    PanelWork update(DemoWorld* world, const OverlayView& overlay);
    bool times_passes() const { return open_ && state_.time_passes; }
    void set_renderer_status(const std::string& text, bool failed) {
        renderer_status_ = text;
        renderer_failed_ = failed;
    }
    // After the scene; timed with the passes (its time joins the overlay's).
    void draw();
    // After present: one frame for the graphs (only while open).
    void record(double end_s, double frame_ms, const PassTimes& passes, const gl::GpuFrameResult& gpu);

private:
    Platform* platform_ = nullptr;
    Settings* settings_ = nullptr;
    bool tried_ = false; // ImGui started, or failed to, at the first F2
    ImguiLayer layer_;
    std::unique_ptr<TunableView> tunables_;
    FrameHistory history_;
    PanelState state_;
    bool open_ = false;
    double panel_ms_ = 0; // the last draw(), when passes are timed
    float last_fragments_ = -1;
    std::uint64_t last_steps_ = 0;
    double last_awake_sum_ = 0;
    std::string renderer_status_; // the last rebuild: its time, or why it failed
    bool renderer_failed_ = false;
};

} // namespace tribbles
