// The overlay's geometry, built on the CPU without GL: status panel (frame
// time, camera mode, tribble count, beat meter) and the key help panel, as
// coloured quads in pixels (y down). Text comes from stb_easy_font, which
// draws each glyph as a few solid quads: no texture, crisp at integer scales.
#pragma once
#include <cstdint>
#include <vector>

#include "render/frame_view.h"

namespace tribbles {

// stb_easy_font's vertex layout: position (z unused) and RGBA8.
struct OverlayVertex {
    float x, y, z;
    std::uint8_t rgba[4];
};
static_assert(sizeof(OverlayVertex) == 16, "stb_easy_font writes 16-byte vertices");

// Quads (4 vertices each) for one frame of the overlay, appended to *out
// (cleared first; its capacity is kept, so a reused vector stops
// allocating). At most max_quads quads; returns the number written.
int build_overlay(const OverlayView& overlay, float beat, int width, int height, int max_quads,
                  std::vector<OverlayVertex>* out);

// Screen pixels per font pixel: the screen height over 360, rounded (1 at
// 360p, 2 at 720p, 3 at 1080p), so text keeps its size relative to the screen.
int overlay_scale(int framebuffer_height);

// The status panel's text ("16.7 ms  60 fps\ncamera: ..."), into buf.
void format_status(const OverlayView& overlay, char* buf, int size);

// Frame time and rate averaged over windows of `window` seconds, so the
// numbers are readable instead of flickering every frame. The time is the
// frame's own work (what an effect costs); the rate counts frames per second
// of wall clock (it includes waiting for vsync).
struct FrameRateMeter {
    double window = 0.25;
    float ms = 0, fps = 0; // of the last finished window
    double work = 0, wall = 0;
    int count = 0;
    void add(double work_seconds, double since_last_frame_seconds);
};

} // namespace tribbles
