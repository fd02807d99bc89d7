// AutoHost without GL: the controller's levels reach the settings the
// renderer is built and drawn from, and add_frame asks for a rebuild exactly
// when a knob read at the build changed (the preset, or the fur's meshes on
// the rungs below half scale), never for the scale alone.
#include <gtest/gtest.h>

#include "app/auto_host.h"
#include "demo/tunables.h"

namespace tribbles {
namespace {

// Headless auto: a frame costs its fragments at auto.headless_fill M/s.
gl::GpuFrameResult frame_of(double fragments) {
    gl::GpuFrameResult r;
    r.valid = true;
    r.fragments = fragments;
    return r;
}

// Feeds slow frames (a second each) until auto sits at its last level
// (low at 0.35); the frames it took.
int walk_to_the_bottom(AutoHost& host, Settings& s) {
    int frames = 0;
    for (; frames < 400 && !(s.quality() == Quality::Low && s.values().auto_quality.scale < 0.36f); ++frames)
        host.add_frame(0, 1.0, frame_of(50e6));
    return frames;
}

// Without auto the scene keeps render.scale_min_height lines: low's 0.6
// draws a 720p view at 432 lines, a 540p one at 360, a 360p one whole.
TEST(SceneScale, KeepsTheMinimumHeightWithoutAuto) {
    struct Case {
        int height;
        float scale;
        int min_height, lines; // the scene's lines drawn
    };
    for (const Case c : {Case{720, 0.6f, 360, 432}, Case{540, 0.6f, 360, 360}, Case{360, 0.6f, 360, 360},
                         Case{180, 0.6f, 360, 180}, Case{180, 0.5f, 1, 90}, Case{720, 1.0f, 1, 720}}) {
        const float s = scene_scale(c.height, c.scale, c.min_height);
        EXPECT_LE(s, 1.0f);
        EXPECT_NEAR(s * float(c.height), float(c.lines), 0.01f) << c.height << " at " << c.scale;
    }
}

TEST(AutoHost, TheRungsBelowHalfScaleReachTheShadowAndFurSettings) {
    Settings s;
    AutoHost host;
    host.init(true, /*headless=*/true, &s);
    EXPECT_FLOAT_EQ(s.values().fur.mesh_error_px, s.find("fur.mesh_error_px")->desc.by_quality[int(Quality::High)]);
    ASSERT_LT(walk_to_the_bottom(host, s), 400);
    EXPECT_FLOAT_EQ(s.values().fur.mesh_error_px, kLowFurMeshErrorPx);
    EXPECT_FLOAT_EQ(s.values().shadow.texels_per_pixel, kLowShadowTexelsPerPixel);
    EXPECT_EQ(s.values().shadow.size, s.find("shadow.size")->desc.by_quality[int(Quality::Low)]);
}

TEST(AutoHost, AsksForARebuildWhenTheFurMeshesChangeNotForTheScaleAlone) {
    Settings s;
    AutoHost host;
    host.init(true, /*headless=*/true, &s);
    Quality preset = s.quality();
    float scale = s.values().auto_quality.scale, mesh = s.values().fur.mesh_error_px;
    int fur_only_rebuilds = 0;
    for (int i = 0; i < 400 && s.values().auto_quality.scale > 0.36f; ++i) {
        // 50 ms frames (1.5x the budget): one level at a time, every rung visited.
        const bool rebuild = host.add_frame(0, 1.0, frame_of(2.5e6));
        const bool preset_moved = s.quality() != preset, mesh_moved = s.values().fur.mesh_error_px != mesh;
        EXPECT_EQ(rebuild, preset_moved || mesh_moved) << "frame " << i << " at scale " << s.values().auto_quality.scale;
        fur_only_rebuilds += rebuild && !preset_moved;
        if (s.values().auto_quality.scale != scale && !preset_moved && !mesh_moved) {
            EXPECT_FALSE(rebuild);
        }
        preset = s.quality();
        scale = s.values().auto_quality.scale;
        mesh = s.values().fur.mesh_error_px;
    }
    EXPECT_EQ(fur_only_rebuilds, 1); // low at 0.5 -> below half: the coarser meshes
}

TEST(AutoHost, ASetFurMeshErrorHoldsAtTheBottom) {
    Settings s;
    std::string error;
    ASSERT_TRUE(s.set("fur.mesh_error_px", "0.25", &error)) << error;
    AutoHost host;
    host.init(true, /*headless=*/true, &s);
    Quality preset = s.quality();
    int other_rebuilds = 0; // rebuilds the preset does not explain
    for (int i = 0; i < 400 && s.values().auto_quality.scale > 0.36f; ++i) {
        other_rebuilds += host.add_frame(0, 1.0, frame_of(50e6)) && s.quality() == preset;
        preset = s.quality();
    }
    EXPECT_EQ(s.quality(), Quality::Low);
    EXPECT_FLOAT_EQ(s.values().fur.mesh_error_px, 0.25f);
    EXPECT_EQ(other_rebuilds, 0);
}

} // namespace
} // namespace tribbles
