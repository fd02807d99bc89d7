#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/fixed_step_clock.h"

using namespace tribbles;

TEST(FixedStepClock, ExactMultiplesNeverLoseAStep) {
    FixedStepClock clock(120, 16);
    for (int frame = 0; frame < 100000; ++frame) ASSERT_EQ(clock.advance(1.0 / 60.0), 2) << frame;
    EXPECT_EQ(clock.steps(), 200000u);
    EXPECT_NEAR(clock.alpha(), 0.0, 1e-6);
}

TEST(FixedStepClock, UnevenRatesAverageOut) {
    FixedStepClock clock(120, 16);
    std::uint64_t steps = 0;
    for (int frame = 0; frame < 50 * 600; ++frame) steps += std::uint64_t(clock.advance(1.0 / 50.0));
    // 600 s at 120 Hz, give or take the step still being accumulated.
    EXPECT_NEAR(double(steps), 72000.0, 1.0);
    EXPECT_GE(clock.alpha(), 0.0);
    EXPECT_LT(clock.alpha(), 1.0);
}

TEST(FixedStepClock, CatchUpIsCappedAfterAStall) {
    FixedStepClock clock(120, 16);
    EXPECT_EQ(clock.advance(5.0), 16); // a 5 s hitch: 16 steps, not 600
    EXPECT_NEAR(clock.dropped_seconds(), 5.0 - 16.0 / 120.0, 1e-9);
    EXPECT_EQ(clock.advance(1.0 / 120.0), 1); // and the next frame is normal again
    EXPECT_LT(clock.alpha(), 1.0);
}

TEST(FixedStepClock, RandomFrameTimesStayBounded) {
    FixedStepClock clock(120, 16);
    std::uint64_t lcg = 12345;
    for (int i = 0; i < 100000; ++i) {
        lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
        const double dt = double(lcg >> 11) / double(1ull << 53) * 0.5; // 0 .. 0.5 s
        const int steps = clock.advance(dt);
        ASSERT_GE(steps, 0);
        ASSERT_LE(steps, 16);
        ASSERT_GE(clock.alpha(), 0.0);
        ASSERT_LT(clock.alpha(), 1.0);
    }
}

TEST(FixedStepClock, BogusFrameTimesDoNoHarm) {
    FixedStepClock clock(120, 16);
    EXPECT_EQ(clock.advance(-1.0), 0);
    EXPECT_EQ(clock.advance(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(clock.advance(std::numeric_limits<double>::infinity()), 16);
    EXPECT_TRUE(std::isfinite(clock.alpha()));
    EXPECT_TRUE(std::isfinite(clock.dropped_seconds()));
}

TEST(FixedStepClock, InterpolationFactorTracksTheRemainder) {
    FixedStepClock clock(100, 16);
    EXPECT_EQ(clock.advance(0.025), 2);
    EXPECT_NEAR(clock.alpha(), 0.5, 1e-9);
}

TEST(FixedStepClock, SimTimeDoesNotDriftOverHours) {
    FixedStepClock clock(120, 16);
    for (int i = 0; i < 60 * 60 * 60 * 3; ++i) clock.advance(1.0 / 60.0); // three hours at 60 fps
    EXPECT_DOUBLE_EQ(clock.sim_time(), 3.0 * 3600.0);
}

TEST(VirtualClock, FrameTimesAreExact) {
    EXPECT_DOUBLE_EQ(virtual_frame_time(0, 60), 0.0);
    EXPECT_DOUBLE_EQ(virtual_frame_time(60, 60), 1.0);
    EXPECT_DOUBLE_EQ(virtual_frame_time(216000, 60), 3600.0);
}
