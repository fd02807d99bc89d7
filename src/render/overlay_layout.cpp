#include "render/overlay_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function" // a header of static functions, not all used
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace tribbles {
namespace {

using Rgba = std::uint8_t[4];
constexpr Rgba kPanel = {12, 14, 20, 200}, kText = {236, 236, 230, 255}, kKey = {255, 214, 120, 255},
               kMeterBack = {70, 70, 78, 230}, kMeter = {255, 160, 60, 255}, kWarn = {255, 120, 110, 255};
constexpr float kLine = 12;  // stb_easy_font's line pitch, font pixels
constexpr float kPad = 5;    // panel padding, font pixels
constexpr float kMargin = 8; // panel to screen edge, screen pixels

// Appends quads to a vector whose capacity the caller reserved, scaling font
// pixels to screen pixels around an origin; never more than max_quads.
struct QuadWriter {
    std::vector<OverlayVertex>* out;
    int max_quads;
    float ox = 0, oy = 0, scale = 1;

    int quads() const { return int(out->size() / 4); }
    void rect(float x0, float y0, float x1, float y1, const Rgba c) {
        if (quads() >= max_quads) return;
        const float xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
        for (int i = 0; i < 4; ++i)
            out->push_back({ox + xs[i] * scale, oy + ys[i] * scale, 0, {c[0], c[1], c[2], c[3]}});
    }
    void text(float x, float y, const char* s, const Rgba c) {
        // stb_easy_font draws a glyph with at most 11 quads.
        const int room = std::min(max_quads - quads(), 11 * int(std::strlen(s)));
        if (room <= 0) return;
        const std::size_t first = out->size();
        out->resize(first + std::size_t(room) * 4); // within the reserved capacity
        unsigned char color[4] = {c[0], c[1], c[2], c[3]};
        const int n = stb_easy_font_print(x, y, const_cast<char*>(s), color, out->data() + first, room * 64);
        out->resize(first + std::size_t(n) * 4);
        for (std::size_t i = first; i < out->size(); ++i) {
            (*out)[i].x = ox + (*out)[i].x * scale;
            (*out)[i].y = oy + (*out)[i].y * scale;
        }
    }
};

float text_width(const char* s) { return float(stb_easy_font_width(const_cast<char*>(s))); }
float text_height(const char* s) { return float(stb_easy_font_height(const_cast<char*>(s))); }

void status_panel(const OverlayView& o, float beat, QuadWriter& w) {
    char status[256];
    format_status(o, status, sizeof status);
    const char* label = "beat ";
    const float meter = 80; // font pixels at beat = 1
    const float lines_h = text_height(status);
    const float width = std::max(text_width(status), text_width(label) + meter) + 2 * kPad;
    const float height = lines_h + kLine + 2 * kPad;
    w.ox = kMargin;
    w.oy = kMargin;
    w.rect(0, 0, width, height, kPanel);
    w.text(kPad, kPad, status, o.mouse_captured ? kText : kWarn);
    // The beat meter: a bar that fills with the music's beat energy.
    const float y = kPad + lines_h, x = kPad + text_width(label);
    w.text(kPad, y, label, kText);
    const float b = std::isfinite(beat) ? std::clamp(beat, 0.0f, 1.0f) : 0.0f;
    w.rect(x, y + 1, x + meter, y + 7, kMeterBack);
    if (b > 0) w.rect(x, y + 1, x + meter * b, y + 7, kMeter);
}

void help_panel(const OverlayView& o, int width, int height, QuadWriter& w) {
    const char* title = "Keys (H or F1 hides this)";
    float keys_w = 0, does_w = text_width(title);
    for (int i = 0; i < o.help_count; ++i) {
        keys_w = std::max(keys_w, text_width(o.help_lines[i].keys));
        does_w = std::max(does_w, text_width(o.help_lines[i].does));
    }
    const float gap = 12;
    const float panel_w = keys_w + gap + does_w + 2 * kPad;
    const float panel_h = kLine * float(o.help_count + 2) + 2 * kPad;
    // Centred, on whole screen pixels so the glyphs stay crisp.
    w.ox = std::max(kMargin, std::floor((float(width) - panel_w * w.scale) * 0.5f));
    w.oy = std::max(kMargin, std::floor((float(height) - panel_h * w.scale) * 0.5f));
    w.rect(0, 0, panel_w, panel_h, kPanel);
    w.text(kPad, kPad, title, kText);
    for (int i = 0; i < o.help_count; ++i) {
        const float y = kPad + kLine * float(i + 2);
        w.text(kPad, y, o.help_lines[i].keys, kKey);
        w.text(kPad + keys_w + gap, y, o.help_lines[i].does, kText);
    }
}

} // namespace

int overlay_scale(int framebuffer_height) { return std::clamp((framebuffer_height + 180) / 360, 1, 8); }

void format_status(const OverlayView& o, char* buf, int size) {
    char target[32] = "";
    if (o.follow_target >= 0) std::snprintf(target, sizeof target, " (tribble %d)", o.follow_target);
    const float ms = std::isfinite(o.frame_ms) ? o.frame_ms : 0.0f, fps = std::isfinite(o.fps) ? o.fps : 0.0f;
    // With --quality auto (or a render scale), what it draws now: "auto: medium at 70%".
    char quality[64] = "";
    const float scale = std::isfinite(o.render_scale) ? o.render_scale : 1.0f;
    if (o.auto_quality || scale < 1.0f)
        std::snprintf(quality, sizeof quality, "%s%s at %.0f%%\n", o.auto_quality ? "auto: " : "quality: ",
                      o.preset ? o.preset : "", double(scale) * 100.0);
    std::snprintf(buf, std::size_t(size), "%.1f ms  %.0f fps\ncamera: %s%s\ntribbles: %d\n%s%s\n", double(ms),
                  double(fps), o.camera_mode ? o.camera_mode : "", target, o.tribbles, quality,
                  o.mouse_captured ? "H: help  F2: panel  M: camera" : "mouse free: Tab or click to capture");
}

int build_overlay(const OverlayView& overlay, float beat, int width, int height, int max_quads,
                  std::vector<OverlayVertex>* out) {
    out->clear();
    if (!overlay.visible || width <= 0 || height <= 0 || max_quads <= 0) return 0;
    QuadWriter w{out, max_quads};
    w.scale = float(overlay_scale(height));
    status_panel(overlay, beat, w);
    if (overlay.help && overlay.help_lines) help_panel(overlay, width, height, w);
    return w.quads();
}

void FrameRateMeter::add(double work_seconds, double since_last_frame_seconds) {
    if (!(work_seconds >= 0 && since_last_frame_seconds >= 0) || !std::isfinite(work_seconds + since_last_frame_seconds))
        return;
    work += work_seconds;
    wall += since_last_frame_seconds;
    ++count;
    if (wall >= window) {
        ms = float(work / count * 1000.0);
        fps = float(count / wall);
        work = wall = 0;
        count = 0;
    }
}

} // namespace tribbles
