#include "ui/frame_graph.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

namespace tribbles {
namespace {

// One colour per slice of a frame, bottom to top.
constexpr ImU32 kShadow = IM_COL32(120, 130, 240, 255), kOpaque = IM_COL32(110, 200, 120, 255),
                kFur = IM_COL32(250, 170, 60, 255), kOverlay = IM_COL32(240, 110, 190, 255),
                kRest = IM_COL32(140, 140, 150, 255), kBack = IM_COL32(20, 22, 30, 255);

void legend_entry(ImU32 colour, const char* name, float ms) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float s = ImGui::GetTextLineHeight();
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 2), ImVec2(p.x + s - 4, p.y + s - 2), colour);
    ImGui::Dummy(ImVec2(s - 2, s));
    ImGui::SameLine();
    ImGui::Text("%s %.2f", name, double(ms));
}

} // namespace

void frame_time_graph(const FrameHistory& h, float height, bool passes_timed) {
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const float width = ImGui::GetContentRegionAvail().x;
    ImGui::InvisibleButton("##frame_time", ImVec2(width, height));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), kBack);
    const std::size_t n = h.size();
    // The scale: the slowest frame shown, rounded up to whole milliseconds.
    const float top = float(int(std::max(h.max_frame_ms(), 1.0f)) + 1);
    const double newest = n ? h.at(n - 1).end_s : 0;
    for (std::size_t i = 0; i < n; ++i) {
        const FrameSample& s = h.at(i);
        const double start = i ? h.at(i - 1).end_s : s.end_s - s.frame_ms / 1000.0;
        const float x1 = p0.x + width * float(1.0 - (newest - s.end_s) / FrameHistory::kSeconds);
        const float x0 = std::min(x1 - 1.0f, p0.x + width * float(1.0 - (newest - start) / FrameHistory::kSeconds));
        const float slices[5] = {s.shadow_ms, s.opaque_ms, s.fur_ms, s.overlay_ms,
                                 s.frame_ms - s.shadow_ms - s.opaque_ms - s.fur_ms - s.overlay_ms};
        const ImU32 colours[5] = {kShadow, kOpaque, kFur, kOverlay, kRest};
        float y = p0.y + height;
        for (int k = 0; k < 5; ++k) {
            const float dy = height * std::max(slices[k], 0.0f) / top;
            if (dy <= 0) continue;
            dl->AddRectFilled(ImVec2(std::max(x0, p0.x), y - dy), ImVec2(x1, y), colours[k]);
            y -= dy;
        }
    }
    char label[64];
    std::snprintf(label, sizeof label, "%.0f ms", double(top));
    dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(220, 220, 220, 255), label);

    const FrameSample m = h.mean();
    ImGui::Text("frame %.2f ms mean over %.0f s; by pass (ms):", double(m.frame_ms), FrameHistory::kSeconds);
    if (!passes_timed) ImGui::TextDisabled("(passes not timed: only the whole frame)");
    legend_entry(kShadow, "shadow", m.shadow_ms);
    ImGui::SameLine();
    legend_entry(kOpaque, "opaque", m.opaque_ms);
    ImGui::SameLine();
    legend_entry(kFur, "fur", m.fur_ms);
    legend_entry(kOverlay, "overlay+panel", m.overlay_ms);
    ImGui::SameLine();
    legend_entry(kRest, "rest", m.frame_ms - m.shadow_ms - m.opaque_ms - m.fur_ms - m.overlay_ms);
}

void fragments_graph(const FrameHistory& h, float height) {
    const FrameSample m = h.mean();
    auto value = [](void* data, int i) {
        const float f = static_cast<const FrameHistory*>(data)->at(std::size_t(i)).fragments;
        return f < 0 ? 0.0f : f / 1e6f;
    };
    // The same height whether or not counts have come in, so the panel's rows stay put.
    char overlay[64];
    if (m.fragments < 0) std::snprintf(overlay, sizeof overlay, "fragments per frame: not counted (yet)");
    else std::snprintf(overlay, sizeof overlay, "fragments %.2f M/frame", double(m.fragments) / 1e6);
    ImGui::PlotLines("##fragments", value, const_cast<FrameHistory*>(&h), m.fragments < 0 ? 0 : int(h.size()), 0,
                     overlay, 0.0f, FLT_MAX, ImVec2(ImGui::GetContentRegionAvail().x, height));
}

} // namespace tribbles
