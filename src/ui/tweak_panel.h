// The live tweak panel's contents (Dear ImGui widgets, no GL): quality
// preset and "reset to preset", the frame-time graph split by pass with
// fragments per frame, camera mode and followed tribble, the beat meter and
// BPM, physics figures, every tunable grouped by subsystem (range, preset
// and help as a tooltip; start-up-only ones greyed) and the key list. It
// shows the figures the overlay shows, so the overlay hides while it is open.
#pragma once
#include <cstdint>
#include <string>

#include "camera/camera_mode.h"
#include "render/frame_view.h"
#include "ui/frame_history.h"
#include "ui/tunable_view.h"

namespace tribbles {

// What the panel shows besides the tunables; the app fills it each frame.
struct PanelFigures {
    const OverlayView* overlay = nullptr; // frame time, fps, camera, followed tribble, tribbles
    CameraMode camera = CameraMode::Free;
    float beat = 0;                       // beat energy now, 0..1
    double bpm = 0;                       // the track's tempo; 0: no track
    std::uint64_t physics_steps = 0;      // since the start
    int steps_last_frame = 0;
    double awake_tribbles = -1;           // mean over the last frame's steps; -1: no step
    const FrameHistory* history = nullptr;
    const HelpLine* keys = nullptr;
    int key_count = 0;
    std::string renderer_status;          // the last renderer rebuild: its time, or why it failed
    bool renderer_failed = false;         // (the old renderer goes on)
};

// What the user asked for this frame besides tunables (those go through the view).
struct PanelRequests {
    bool switch_camera = false;
    CameraMode camera = CameraMode::Free;
    bool next_tribble = false;
    int auto_quality = -1; // the quality combo: 1 turned auto on, 0 off, -1 unchanged
};

// The panel's own state between frames.
struct PanelState {
    bool time_passes = true; // glFinish after each pass while open, for the split
    bool keys_open = false;  // H or F1 while the panel is open
};

// Builds the panel window; call between ImguiLayer::begin_frame and end_frame.
PanelRequests build_tweak_panel(const PanelFigures& figures, TunableView* tunables, PanelState* state);

} // namespace tribbles
