// --quality auto's controller on synthetic frame times: a model of what each
// level costs (preset cost x scale squared, optionally noisy), frames fed
// with the clock advancing by their own time, as in a window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "demo/auto_quality.h"
#include "demo/auto_tunables.h"

namespace tribbles {
namespace {

// Cost of a preset relative to high (the shadow map and fur shells shrink with it).
double preset_cost(Quality q) { return q == Quality::Low ? 0.36 : q == Quality::Medium ? 0.6 : 1.0; }

// A frame of `level` when high at full scale costs high_ms.
double model_ms(const AutoLevel& l, double high_ms) { return high_ms * preset_cost(l.preset) * l.scale * l.scale; }

// A fixed-seed uniform noise in [-1, 1).
struct Noise {
    std::uint32_t state = 12345;
    double next() {
        state = state * 1664525u + 1013904223u;
        return double(state >> 8) / double(1u << 23) - 1.0;
    }
};

struct Trace {
    std::vector<int> levels;  // after each frame
    std::vector<double> end_s; // the clock at each frame's end
    int changes_after(double start_s) const { return changes_from(first_frame_after(start_s)); }
    int first_frame_after(double s) const {
        for (std::size_t i = 0; i < end_s.size(); ++i)
            if (end_s[i] >= s) return int(i);
        return int(end_s.size());
    }
    int changes_from(int frame) const {
        int n = 0;
        for (std::size_t i = std::size_t(std::max(frame, 1)); i < levels.size(); ++i) n += levels[i] != levels[i - 1];
        return n;
    }
};

// Feeds frames for `seconds` of clock; ms_of gives the frame time at a level.
Trace simulate(AutoQuality& a, double seconds, const std::function<double(const AutoLevel&)>& ms_of, Trace run = {}) {
    double t = run.end_s.empty() ? 0 : run.end_s.back();
    const double end = t + seconds;
    while (t < end) {
        const double ms = ms_of(a.current());
        a.add_frame(ms, ms / 1000.0);
        t += ms / 1000.0;
        run.levels.push_back(a.level());
        run.end_s.push_back(t);
    }
    return run;
}

TEST(AutoLadder, GoesFromHighAtFullScaleToLowAtTheSmallestScale) {
    const std::vector<AutoLevel> l = auto_ladder(0.5f);
    ASSERT_GE(l.size(), 5u);
    EXPECT_EQ(l.front().preset, Quality::High);
    EXPECT_FLOAT_EQ(l.front().scale, 1.0f);
    EXPECT_EQ(l.back().preset, Quality::Low);
    EXPECT_FLOAT_EQ(l.back().scale, 0.5f);
    for (std::size_t i = 1; i < l.size(); ++i) { // every step takes detail away, one knob at a time
        const bool scale_down = l[i].scale < l[i - 1].scale, preset_down = int(l[i].preset) < int(l[i - 1].preset);
        EXPECT_TRUE(scale_down != preset_down) << "step " << i;
        EXPECT_LE(l[i].scale, l[i - 1].scale);
        EXPECT_LE(int(l[i].preset), int(l[i - 1].preset));
    }
}

TEST(AutoLadder, APinnedScaleOnlyMovesThePreset) {
    const std::vector<AutoLevel> l = auto_ladder(0.5f, 0.75f);
    ASSERT_EQ(l.size(), 3u);
    for (const AutoLevel& x : l) EXPECT_FLOAT_EQ(x.scale, 0.75f);
    EXPECT_EQ(l[2].preset, Quality::Low);
}

TEST(AutoQuality, StepsDownWhenFramesAreSlow) {
    AutoQuality a(auto_ladder(0.5f), 30);
    // llvmpipe at 720p: high ~390 ms. Nothing on the ladder holds 30 fps.
    const Trace run = simulate(a, 30, [](const AutoLevel& l) { return model_ms(l, 390); });
    for (std::size_t i = 1; i < run.levels.size(); ++i) ASSERT_GE(run.levels[i], run.levels[i - 1]) << "went up at " << i;
    EXPECT_EQ(a.level(), a.level_count() - 1);
    const AutoQuality::Report& r = a.report();
    EXPECT_GT(r.downs, 0);
    EXPECT_EQ(r.ups, 0);
    EXPECT_LT(r.final_ms, r.start_ms * 0.5);
    EXPECT_FLOAT_EQ(r.min_scale_used, 0.5f);
    EXPECT_NEAR(r.seconds_at[0] + r.seconds_at[1] + r.seconds_at[2] + r.seconds_at[3], run.end_s.back(), 1e-6);
}

TEST(AutoQuality, ReachesTheBottomWithinSecondsOfSlowFrames) {
    AutoQuality a(auto_ladder(0.5f), 30);
    const Trace run = simulate(a, 60, [](const AutoLevel& l) { return model_ms(l, 390); });
    int bottom = 0;
    while (run.levels[std::size_t(bottom)] != a.level_count() - 1) ++bottom;
    EXPECT_LT(run.end_s[std::size_t(bottom)], 15.0);
}

// Far over budget the first step down goes as far as the frame time says
// (each level ~1.45x cheaper), never past the first level that holds the
// rate: from 390 ms a frame the bottom in one change, not three.
TEST(AutoQuality, JumpsAsFarAsTheFrameTimeSaysAndNoFurther) {
    const std::vector<AutoLevel> ladder = auto_ladder(0.5f);
    const int last = int(ladder.size()) - 1;
    for (double high_ms : {390.0, 200.0, 120.0}) {
        const auto ms_of = [&](const AutoLevel& l) { return model_ms(l, high_ms); };
        int fits = 0; // the first level within the budget (or the last)
        while (fits < last && ms_of(ladder[std::size_t(fits)]) > 1000.0 / 30) ++fits;
        AutoQuality a(ladder, 30);
        const Trace run = simulate(a, 10, ms_of);
        std::size_t first = 0;
        while (first < run.levels.size() && run.levels[first] == 0) ++first;
        ASSERT_LT(first, run.levels.size()) << high_ms;
        EXPECT_GE(run.levels[first], 2) << high_ms;
        EXPECT_LE(run.levels[first], fits) << high_ms;
        EXPECT_GE(run.levels[first], fits - 1) << high_ms; // within a step of it
    }
    AutoQuality a(ladder, 30);
    simulate(a, 10, [](const AutoLevel& l) { return model_ms(l, 390); });
    EXPECT_EQ(a.level(), last);
    EXPECT_EQ(a.report().changes, 1);
}

TEST(AutoQuality, StepsBackUpWhenFramesAreFast) {
    AutoQuality a(auto_ladder(0.5f), 30);
    Trace run = simulate(a, 30, [](const AutoLevel& l) { return model_ms(l, 390); });
    ASSERT_EQ(a.level(), a.level_count() - 1);
    // The load goes away (a GPU, a smaller window): every level is cheap.
    run = simulate(a, 60, [](const AutoLevel& l) { return model_ms(l, 8); }, run);
    EXPECT_EQ(a.level(), 0);
    EXPECT_GT(a.report().ups, 0);
}

TEST(AutoQuality, SettlesOnTheMostDetailedLevelThatHoldsTheRate) {
    AutoQuality a(auto_ladder(0.5f), 30);
    // 90 ms at high: medium at 0.7 (~26 ms) holds 33 ms, medium at 0.85 (~39 ms) does not.
    simulate(a, 60, [](const AutoLevel& l) { return model_ms(l, 90); });
    EXPECT_EQ(a.current().preset, Quality::Medium);
    EXPECT_FLOAT_EQ(a.current().scale, 0.7f);
}

TEST(AutoQuality, StaysOnTheLadderWhateverItIsFed) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
    const double feed[] = {1e12, 0, nan, inf, -5, 1e300, 3, -inf, 1e-300, 500};
    for (float min_scale : {0.5f, 0.6f, 0.75f, 1.0f}) { // ladders of odd and even length
        AutoQuality a(auto_ladder(min_scale), 30);
        for (int i = 0; i < 2000; ++i) {
            a.add_frame(feed[i % 10], i % 7 == 0 ? nan : 0.25);
            ASSERT_GE(a.level(), 0);
            ASSERT_LT(a.level(), a.level_count());
        }
        for (int i = 0; i < 400; ++i) {
            a.add_frame(1e9, 1.0);
            ASSERT_LT(a.level(), a.level_count()) << min_scale;
        }
        EXPECT_EQ(a.level(), a.level_count() - 1);
        EXPECT_GE(a.current().scale, min_scale);
        for (int i = 0; i < 4000; ++i) a.add_frame(0, 1.0);
        EXPECT_EQ(a.level(), 0);
    }
}

TEST(AutoQuality, SkipsTheFrameAfterAChangeAndHoldsBeforeTheNext) {
    AutoQuality a(auto_ladder(0.5f), 30);
    std::vector<int> changed_at;
    for (int i = 0; i < 12; ++i)
        if (a.add_frame(i == 0 || i == 4 ? 1.0 : 50.0, 1.0)) changed_at.push_back(i); // cheap skipped frames
    // (50 ms: 1.5x the budget, one level at a time)
    // Frame 0 is skipped, frames 1..3 are the hold; frame 4 is skipped again.
    ASSERT_GE(changed_at.size(), 2u);
    EXPECT_EQ(changed_at[0], 3);
    EXPECT_EQ(changed_at[1], 7);
}

TEST(AutoQuality, DoesNotSwingOnASteadyLoadNearTheDownThreshold) {
    // Level 2 (medium at 0.85) costs 1.05 x budget, just under the down
    // threshold, with +-8% noise: at most one step down, then it stays.
    const std::vector<AutoLevel> ladder = auto_ladder(0.5f);
    const double high_ms = 1.05 * (1000.0 / 30) / model_ms(ladder[2], 1.0);
    AutoQuality a(ladder, 30);
    Noise noise;
    const Trace run = simulate(a, 300, [&](const AutoLevel& l) { return model_ms(l, high_ms) * (1 + 0.08 * noise.next()); });
    EXPECT_LE(run.changes_after(30), 1);
}

// A lumpy ladder: the step from level 1 to level 0 more than doubles the
// cost, so level 1 (0.6 x budget) is below the up threshold and level 0
// (1.5 x budget) is above the down threshold.
const std::vector<AutoLevel> kLumpy = {{Quality::High, 1.0f}, {Quality::Medium, 1.0f}};
double lumpy_ms(const AutoLevel& l) { return (l.preset == Quality::High ? 1.5 : 0.6) * 1000.0 / 30; }

TEST(AutoQuality, DoesNotStepUpWhereTheMeasuredStepWouldNotFit) {
    AutoQuality a(kLumpy, 30);
    simulate(a, 300, lumpy_ms);
    EXPECT_EQ(a.report().changes, 1); // down once; the step back up is known to cost 2.5x
    EXPECT_EQ(a.level(), 1);
}

TEST(AutoQuality, BacksOffWhenAStepUpIsUndoneAtOnce) {
    AutoRule blind; // no prediction: only the back-off keeps it from swinging
    blind.fit_ratio = 1e9;
    AutoQuality a(kLumpy, 30, blind);
    const Trace run = simulate(a, 300, lumpy_ms);
    // Probing every up_hold_s (2 s) would be ~200 changes; backing off to 32 s is a dozen or so.
    EXPECT_LE(run.changes_after(100), 16);
    EXPECT_GE(a.report().ups, 1); // it does still try
}

// The default ladder (auto.min_scale's default) goes below low at half
// scale, where a 720p window on llvmpipe still misses 30 fps: those rungs are
// reached when low at 0.5 is too slow, held on a noisy load that fits them,
// and left when the load eases. They draw a tighter shadow map and coarser
// fur meshes.
TEST(AutoQuality, ReachesAndLeavesTheRungsBelowLowAtHalfScale) {
    const std::vector<AutoLevel> ladder = auto_ladder(AutoTunables{}.min_scale);
    ASSERT_EQ(ladder.back().preset, Quality::Low);
    ASSERT_LT(ladder.back().scale, 0.5f);
    EXPECT_FLOAT_EQ(ladder.back().shadow_texels_per_pixel, kLowShadowTexelsPerPixel);
    for (const AutoLevel& l : ladder) {
        EXPECT_EQ(l.shadow_texels_per_pixel > 0, l.scale < 0.5f - 1e-3f);
        EXPECT_EQ(l.fur_mesh_error_px > 0, l.scale < 0.5f - 1e-3f);
    }
    EXPECT_FLOAT_EQ(ladder.back().fur_mesh_error_px, kLowFurMeshErrorPx);
    const int half = int(std::find_if(ladder.begin(), ladder.end(), [](const AutoLevel& l) {
                             return l.preset == Quality::Low && l.scale == 0.5f;
                         }) - ladder.begin());
    ASSERT_LT(half, int(ladder.size()) - 1);
    AutoQuality a(ladder, 30);
    Noise noise;
    const double slow_high_ms = 60 / model_ms(ladder[std::size_t(half)], 1.0); // low at 0.5: 60 ms
    Trace run = simulate(a, 120, [&](const AutoLevel& l) { return model_ms(l, slow_high_ms) * (1 + 0.08 * noise.next()); });
    EXPECT_EQ(a.level(), a.level_count() - 1);
    EXPECT_EQ(run.changes_after(30), 0); // settled: no swinging on the noise
    run = simulate(a, 120, [&](const AutoLevel& l) { return model_ms(l, slow_high_ms / 2); }, run);
    EXPECT_LE(a.level(), half); // half the load: back to low at 0.5 or above
}

} // namespace
} // namespace tribbles
