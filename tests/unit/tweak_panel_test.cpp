// The tweak panel without a window: its frame history, its view of the
// tunables (how each change reaches the demo, presets, resets) and its
// widgets run on Dear ImGui with no backend at all (a "null" frame).
#include <gtest/gtest.h>

#include <imgui.h>

#include "app/auto_host.h"
#include "app/controls.h"
#include "demo/tunables.h"
#include "ui/frame_history.h"
#include "ui/tunable_view.h"
#include "ui/tweak_panel.h"

using namespace tribbles;

namespace {

// The demo's own tunables, as the app has them (a Settings holds every table).
struct WithTunables : ::testing::Test {
    Settings s;
};
using DemoTunableView = WithTunables;
using DemoTweakPanel = WithTunables;

int row_of(const TunableView& v, const std::string& name) {
    for (std::size_t i = 0; i < v.rows().size(); ++i)
        if (v.rows()[i].name == name) return int(i);
    ADD_FAILURE() << "no row " << name;
    return 0;
}

} // namespace

TEST(FrameHistory, KeepsTheLastSecondsOldestFirst) {
    FrameHistory h;
    for (int i = 0; i < 100; ++i) h.add({i * 0.1, float(i), 0, 0, 0, 0, -1}); // 10 fps for 10 s
    ASSERT_EQ(h.size(), 41u); // 5.9 .. 9.9 s: within 4 s of the newest
    EXPECT_EQ(h.at(0).frame_ms, 59.0f);
    EXPECT_EQ(h.at(40).frame_ms, 99.0f);
    EXPECT_FLOAT_EQ(h.mean().frame_ms, 79.0f);
    EXPECT_EQ(h.max_frame_ms(), 99.0f);
    EXPECT_EQ(h.mean().fragments, -1.0f); // none known
}

TEST(FrameHistory, WrapsAtItsCapacityAndAveragesKnownFragmentsOnly) {
    FrameHistory h;
    const std::size_t n = FrameHistory::kCapacity + 10;
    for (std::size_t i = 0; i < n; ++i) h.add({i * 0.001, 1, 0, 0, 0, 0, i % 2 ? 100.0f : -1.0f});
    ASSERT_EQ(h.size(), FrameHistory::kCapacity); // all within 4 s, the ring holds the newest
    EXPECT_DOUBLE_EQ(h.at(h.size() - 1).end_s, (n - 1) * 0.001);
    EXPECT_DOUBLE_EQ(h.at(0).end_s, 10 * 0.001);
    EXPECT_FLOAT_EQ(h.mean().fragments, 100.0f);
}

TEST_F(DemoTunableView, ShowsEveryTunableGroupedBySubsystem) {
    TunableView v(&s);
    ASSERT_EQ(v.rows().size(), s.entries().size());
    const TunableRow& shells = v.rows()[std::size_t(row_of(v, "fur.shells"))];
    EXPECT_EQ(shells.group, "fur");
    EXPECT_EQ(shells.kind, TunableKind::Int);
    EXPECT_EQ(shells.min, 1);
    EXPECT_EQ(shells.max, 128);
    EXPECT_EQ(shells.value, 32); // high
    EXPECT_EQ(shells.preset, 32);
}

TEST(TunableView, SaysHowEachChangeReachesTheDemo) {
    // Re-read every frame by the shadow pass.
    EXPECT_EQ(tunable_effect("shadow.size"), TunableEffect::Live);
    EXPECT_EQ(tunable_effect("shadow.normal_bias"), TunableEffect::Live);
    // Compiled into shaders or read when the passes are built.
    EXPECT_EQ(tunable_effect("shadow.pcf"), TunableEffect::Renderer);
    EXPECT_EQ(tunable_effect("shadow.enabled"), TunableEffect::Renderer);
    EXPECT_EQ(tunable_effect("fur.shells"), TunableEffect::Renderer);
    EXPECT_EQ(tunable_effect("cull.enabled"), TunableEffect::Renderer);
    EXPECT_EQ(tunable_effect("light.speed"), TunableEffect::World);
    EXPECT_EQ(tunable_effect("camera.blend_seconds"), TunableEffect::World);
    // The physics world, the music and the window are built once.
    EXPECT_EQ(tunable_effect("physics.hz"), TunableEffect::Restart);
    EXPECT_EQ(tunable_effect("music.buffers"), TunableEffect::Restart);
    EXPECT_EQ(tunable_effect("gl.debug"), TunableEffect::Restart);
}

TEST_F(DemoTunableView, ChangesClampAndPendUntilTaken) {
    TunableView v(&s);
    EXPECT_EQ(v.set(row_of(v, "fur.shells"), 500), TunableEffect::Renderer);
    EXPECT_EQ(s.values().fur.shells, 128); // clamped to the range
    EXPECT_EQ(v.rows()[std::size_t(row_of(v, "fur.shells"))].value, 128);
    EXPECT_EQ(v.set(row_of(v, "fur.shells"), 128), TunableEffect::Live); // no change, nothing to do
    v.set(row_of(v, "light.speed"), 3);
    const TunableView::Pending p = v.take_pending();
    EXPECT_TRUE(p.renderer);
    EXPECT_TRUE(p.world);
    const TunableView::Pending again = v.take_pending();
    EXPECT_FALSE(again.renderer || again.world);
    v.set(row_of(v, "shadow.size"), 1024); // read every frame: nothing to redo
    EXPECT_FALSE(v.take_pending().renderer);
}

TEST_F(DemoTunableView, PresetsAndResetReachEveryTunableEvenSetOnes) {
    std::string error;
    ASSERT_TRUE(s.set("fur.shells", "7", &error)); // as --set would
    TunableView v(&s);
    v.set(row_of(v, "shadow.pcf"), 5);
    v.set_quality(Quality::Low);
    EXPECT_EQ(s.quality(), Quality::Low);
    EXPECT_EQ(s.values().fur.shells, 12);
    EXPECT_EQ(s.values().shadow.pcf, 1);
    EXPECT_EQ(v.rows()[std::size_t(row_of(v, "fur.shells"))].preset, 12);
    v.set(row_of(v, "fur.shells"), 99);
    v.reset_to_preset();
    EXPECT_EQ(s.values().fur.shells, 12);
    EXPECT_TRUE(v.take_pending().renderer);
}

// Dear ImGui with no backend: the panel's widgets build frames of draw data.
TEST_F(DemoTweakPanel, BuildsOnANullImGuiFrame) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(800, 600);
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // the atlas a renderer would upload
    TunableView v(&s);
    FrameHistory history;
    for (int i = 0; i < 50; ++i) history.add({i * 0.02, 16, 2, 5, 8, 1, 1e6f});
    OverlayView overlay;
    overlay.camera_mode = "follow";
    overlay.follow_target = 3;
    PanelFigures f;
    f.overlay = &overlay;
    f.camera = CameraMode::Follow;
    f.bpm = 120;
    f.history = &history;
    f.keys = kKeyHelp;
    f.key_count = kKeyHelpCount;
    PanelState state;
    state.keys_open = true;
    for (int frame = 0; frame < 3; ++frame) {
        io.DeltaTime = 1.0f / 60;
        ImGui::NewFrame();
        const PanelRequests r = build_tweak_panel(f, &v, &state);
        EXPECT_FALSE(r.switch_camera || r.next_tribble); // nobody clicked
        ImGui::Render();
    }
    EXPECT_GT(ImGui::GetDrawData()->TotalVtxCount, 1000);
    EXPECT_TRUE(state.keys_open);
    ImGui::DestroyContext();
}

// Auto steps the preset with apply_quality(), which puts every knob not
// pinned back at the preset's value: one moved in the panel is pinned, so it
// holds (and one never touched follows the preset).
TEST_F(WithTunables, AKnobMovedInThePanelHoldsWhileAutoStepsThePreset) {
    TunableView v(&s);
    v.set(row_of(v, "fur.shells"), 5);
    AutoHost host;
    host.init(true, /*headless=*/true, &s); // the modelled cost: fragments at auto.headless_fill M/s
    gl::GpuFrameResult slow;
    slow.valid = true;
    slow.fragments = 50e6; // a second a frame at 50 M/s: far over budget
    bool moved = false;
    for (int i = 0; i < 20 && !moved; ++i) moved = host.add_frame(0, 1.0, slow);
    ASSERT_TRUE(moved);
    ASSERT_NE(s.quality(), Quality::High);
    EXPECT_EQ(s.values().fur.shells, 5);
    EXPECT_EQ(s.values().shadow.size, s.find("shadow.size")->desc.by_quality[int(s.quality())]);
}
