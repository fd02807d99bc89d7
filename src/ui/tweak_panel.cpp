#include "ui/tweak_panel.h"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "ui/frame_graph.h"

namespace tribbles {
namespace {

constexpr float kPanelWidth = 400; // pixels; the panel sits at the left edge, full height
constexpr float kMargin = 8;

const char* slider_format(const TunableRow& r) {
    const double span = r.max - r.min;
    return span >= 100 ? "%.0f" : span >= 10 ? "%.1f" : "%.2f";
}

void tunable_tooltip(const TunableRow& r) {
    if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
    const std::string min = format_tunable_value(r.kind, r.min), max = format_tunable_value(r.kind, r.max);
    ImGui::Text("%s  (%s..%s; preset %s)", r.name.c_str(), min.c_str(), max.c_str(),
                format_tunable_value(r.kind, r.preset).c_str());
    ImGui::TextUnformatted(r.help);
    ImGui::TextDisabled("%s", tunable_effect_note(r.effect));
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

// One widget for one tunable: a checkbox or a slider labelled with the knob's
// name after the group ("shells" in "fur"). Ctrl+click types a value.
void tunable_widget(TunableView* view, int i) {
    const TunableRow& r = view->rows()[std::size_t(i)];
    const char* knob = r.name.c_str() + r.group.size() + 1;
    const bool restart = r.effect == TunableEffect::Restart;
    ImGui::PushID(i);
    ImGui::BeginDisabled(restart);
    char label[96];
    std::snprintf(label, sizeof label, "%s%s%s", knob, restart ? " (restart)" : "", r.value != r.preset ? " *" : "");
    if (r.kind == TunableKind::Bool) {
        bool on = r.value != 0;
        if (ImGui::Checkbox(label, &on)) view->set(i, on ? 1 : 0);
    } else if (r.kind == TunableKind::Int) {
        int v = int(r.value);
        if (ImGui::SliderInt(label, &v, int(r.min), int(r.max), "%d", ImGuiSliderFlags_AlwaysClamp)) view->set(i, v);
    } else {
        float v = float(r.value);
        if (ImGui::SliderFloat(label, &v, float(r.min), float(r.max), slider_format(r), ImGuiSliderFlags_AlwaysClamp))
            view->set(i, v);
    }
    ImGui::EndDisabled();
    tunable_tooltip(r);
    ImGui::PopID();
}

// The presets and, last, auto (which then moves the preset itself).
void quality_row(const OverlayView* overlay, TunableView* view, PanelRequests* out) {
    const bool auto_on = overlay && overlay->auto_quality;
    int q = auto_on ? kQualityCount : int(view->quality());
    const char* names[kQualityCount + 1];
    for (int i = 0; i < kQualityCount; ++i) names[i] = quality_name(Quality(i));
    names[kQualityCount] = "auto";
    ImGui::SetNextItemWidth(140);
    if (ImGui::Combo("quality", &q, names, kQualityCount + 1)) {
        if (q == kQualityCount) {
            out->auto_quality = 1;
        } else {
            view->set_quality(Quality(q));
            if (auto_on) out->auto_quality = 0;
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("reset to preset")) view->reset_to_preset();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("every tunable back to the %s preset (--set ones too)",
                                                  quality_name(view->quality()));
}

// Groups in the order the table lists them, one collapsing header each.
void tunable_groups(TunableView* view) {
    const std::vector<TunableRow>& rows = view->rows();
    std::vector<std::string> groups;
    for (const TunableRow& r : rows)
        if (std::find(groups.begin(), groups.end(), r.group) == groups.end()) groups.push_back(r.group);
    for (const std::string& g : groups) {
        ImGui::SetNextItemOpen(g == "fur", ImGuiCond_Once);
        if (!ImGui::CollapsingHeader(g.c_str())) continue;
        for (int i = 0; i < int(rows.size()); ++i)
            if (rows[std::size_t(i)].group == g) tunable_widget(view, i);
    }
}

void camera_section(const PanelFigures& f, PanelRequests* out) {
    for (int m = 0; m < kCameraModeCount; ++m) {
        if (m) ImGui::SameLine();
        if (ImGui::RadioButton(camera_mode_name(CameraMode(m)), f.camera == CameraMode(m)) && f.camera != CameraMode(m)) {
            out->switch_camera = true;
            out->camera = CameraMode(m);
        }
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(f.camera != CameraMode::Follow);
    if (ImGui::Button("next tribble")) out->next_tribble = true;
    ImGui::EndDisabled();
    if (f.overlay && f.overlay->follow_target >= 0) ImGui::Text("following tribble %d", f.overlay->follow_target);
    else ImGui::TextDisabled("following no tribble (follow mode picks one)");
}

void world_figures(const PanelFigures& f) {
    char beat[32];
    std::snprintf(beat, sizeof beat, "beat %.2f", double(f.beat));
    ImGui::ProgressBar(f.beat, ImVec2(180, 0), beat);
    ImGui::SameLine();
    if (f.bpm > 0) ImGui::Text("%.1f BPM", f.bpm);
    else ImGui::TextDisabled("no track");
    const int tribbles = f.overlay ? f.overlay->tribbles : 0;
    ImGui::Text("physics: %llu steps, %d this frame", (unsigned long long)f.physics_steps, f.steps_last_frame);
    if (f.awake_tribbles >= 0) ImGui::Text("awake: %.0f of %d tribbles", f.awake_tribbles, tribbles);
    else ImGui::Text("awake: no step this frame (%d tribbles)", tribbles);
}

void keys_section(const PanelFigures& f, PanelState* state) {
    ImGui::SetNextItemOpen(state->keys_open);
    state->keys_open = ImGui::CollapsingHeader("keys (H or F1)");
    if (!state->keys_open) return;
    for (int i = 0; i < f.key_count; ++i) {
        ImGui::TextColored(ImVec4(1.0f, 0.84f, 0.47f, 1.0f), "%-8s", f.keys[i].keys);
        ImGui::SameLine(90);
        ImGui::TextUnformatted(f.keys[i].does);
    }
}

} // namespace

PanelRequests build_tweak_panel(const PanelFigures& f, TunableView* tunables, PanelState* state) {
    PanelRequests out;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(kMargin, kMargin), ImGuiCond_Once);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y - 2 * kMargin), ImGuiCond_Once);
    ImGui::Begin("Tribbles: tweaks (F2 closes)", nullptr, ImGuiWindowFlags_NoCollapse);
    ImGui::PushItemWidth(kPanelWidth * 0.5f);
    if (f.overlay) ImGui::Text("%.1f ms  %.0f fps   %s camera", double(f.overlay->frame_ms), double(f.overlay->fps),
                               f.overlay->camera_mode);
    quality_row(f.overlay, tunables, &out);
    if (f.overlay && f.overlay->auto_quality)
        ImGui::Text("auto: %s at %.0f%% of the window", f.overlay->preset, double(f.overlay->render_scale) * 100.0);
    if (f.renderer_failed) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", f.renderer_status.c_str());
    else ImGui::TextDisabled("%s", f.renderer_status.empty() ? "renderer as started" : f.renderer_status.c_str());
    if (f.history) {
        frame_time_graph(*f.history, 70, state->time_passes);
        fragments_graph(*f.history, 36);
    }
    ImGui::Checkbox("time passes (glFinish after each)", &state->time_passes);
    camera_section(f, &out);
    world_figures(f);
    ImGui::Separator();
    tunable_groups(tunables);
    keys_section(f, state);
    ImGui::PopItemWidth();
    ImGui::End();
    return out;
}

} // namespace tribbles
