// The physics under stress (issue 3's test list): bit-identical reruns, ten
// simulated minutes of a 200-tribble crowd, energy with nothing driving it,
// frame-time stalls through the fixed-step clock, 1000 tribbles, tiny and
// huge radii, jumps 100 times too strong, and a step path that allocates
// nothing. Assertions are on simulated quantities, never on wall-clock time.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include <LinearMath/btAlignedAllocator.h>

#include "core/fixed_step_clock.h"
#include "core/rng.h"
#include "physics/physics_world.h"

using namespace tribbles;

// Counting allocators: every operator new of this process, and every
// allocation Bullet makes through btAlignedAlloc.
namespace {
std::atomic<long> g_news{0}, g_bullet_allocs{0};
void* counting_bullet_alloc(size_t size) {
    ++g_bullet_allocs;
    return std::malloc(size);
}
void counting_bullet_free(void* p) { std::free(p); }
} // namespace
void* operator new(std::size_t size) {
    ++g_news;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

PhysicsDesc demo_desc(int tribbles, std::uint64_t seed = 1) {
    PhysicsDesc d;
    d.seed = seed;
    d.tribbles = tribbles;
    d.scripted = default_scripted_path(d.room);
    return d;
}

void init_or_fail(PhysicsWorld& w, const PhysicsDesc& d) {
    std::string error;
    ASSERT_TRUE(w.init(d, &error)) << error;
}

int steps_for(const PhysicsWorld& w, double seconds) { return int(std::lround(seconds / w.step_seconds())); }

void expect_clean(const PhysicsWorld& w, double max_penetration) {
    EXPECT_EQ(w.stats().nan_count, 0u);
    EXPECT_EQ(w.stats().escaped, 0u);
    EXPECT_LT(w.stats().max_penetration, max_penetration);
    for (int i = 0; i < w.body_count(); ++i) {
        const BodyState b = w.body(i);
        ASSERT_TRUE(std::isfinite(b.position.x) && std::isfinite(b.position.y) && std::isfinite(b.position.z)) << i;
        ASSERT_TRUE(w.room().contains(glm::vec3(b.position))) << i;
    }
}

double rest_energy(const PhysicsWorld& w) { // every tribble on the floor, still
    double e = 0;
    for (int i = 0; i < w.tribble_count(); ++i) e += w.body(i).mass * 9.81 * w.body(i).radius;
    return e;
}

} // namespace

TEST(Determinism, SameSeedSameTrajectoriesBitForBit) {
    PhysicsWorld a, b, other;
    init_or_fail(a, demo_desc(80, 5));
    init_or_fail(b, demo_desc(80, 5));
    init_or_fail(other, demo_desc(80, 6));
    std::vector<double> sa, sb, so;
    bool differs = false;
    for (int check = 0; check < 30; ++check) { // 15 s, compared every half second
        for (int i = 0; i < steps_for(a, 0.5); ++i) a.step(), b.step(), other.step();
        a.snapshot(&sa);
        b.snapshot(&sb);
        other.snapshot(&so);
        ASSERT_EQ(sa.size(), sb.size());
        ASSERT_EQ(0, std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double))) << "diverged by " << check * 0.5 + 0.5 << " s";
        differs = differs || sa != so;
    }
    EXPECT_TRUE(differs); // and the seed matters
    EXPECT_GT(a.stats().jumps, 80u);
}

TEST(LongRun, CrowdOfTwoHundredForTenMinutes) {
    PhysicsWorld w;
    init_or_fail(w, demo_desc(200));
    const double rest = rest_energy(w);
    // Energy above rest, checked every simulated second: a blow-up shows as
    // growth, so later minutes may never carry more than the first did, twice.
    double early_peak = 0, late_peak = 0;
    for (int second = 0; second < 600; ++second) {
        for (int i = 0; i < steps_for(w, 1.0); ++i) w.step();
        const double excess = w.total_energy() - rest;
        ASSERT_TRUE(std::isfinite(excess)) << second;
        (second < 60 ? early_peak : late_peak) = std::max(second < 60 ? early_peak : late_peak, excess);
        ASSERT_EQ(w.stats().nan_count, 0u) << second;
        ASSERT_EQ(w.stats().escaped, 0u) << second;
    }
    EXPECT_EQ(w.stats().steps, 72000u);
    expect_clean(w, 0.03);
    EXPECT_LT(late_peak, 2 * early_peak);
    EXPECT_GT(w.stats().jumps, 20000u); // they really did jump all along
    RecordProperty("max_penetration_mm", std::to_string(w.stats().max_penetration * 1000));
    RecordProperty("energy_peaks", std::to_string(early_peak) + " " + std::to_string(late_peak));
}

TEST(LongRun, EnergyOnlyDecaysWhenNothingDrivesTheCrowd) {
    // No jumps, no special tribble: from the dropped start, kinetic plus
    // potential energy may only fall. "Contact noise" is what the position
    // corrections lift: at most a millimetre per tribble at once.
    PhysicsDesc d = demo_desc(200);
    d.jumps.scale = 0;
    d.scripted.reset();
    PhysicsWorld w;
    init_or_fail(w, d);
    double noise = 0;
    for (int i = 0; i < w.tribble_count(); ++i) noise += w.body(i).mass * 9.81 * 0.001;
    const double start = w.total_energy();
    double lowest = start, worst_rise = 0;
    for (int i = 0; i < steps_for(w, 600.0); ++i) {
        w.step();
        const double e = w.total_energy();
        worst_rise = std::max(worst_rise, e - lowest);
        lowest = std::min(lowest, e);
    }
    const double end = w.total_energy();
    RecordProperty("worst_rise_J", std::to_string(worst_rise));
    RecordProperty("noise_J", std::to_string(noise));
    EXPECT_LT(worst_rise, noise);
    EXPECT_LT(end, start - 0.5 * (start - rest_energy(w))); // it decayed: the drop's energy is gone
    for (int i = 0; i < w.tribble_count(); ++i) {
        EXPECT_FALSE(w.body(i).awake) << i; // and everything came to rest
        EXPECT_LT(glm::length(w.body(i).velocity), 1e-6) << i;
    }
    expect_clean(w, 0.03);
}

namespace {
// Drives a world through the app's clock with the given frame times; returns
// the most steps any one frame asked for.
template <class FrameTimes>
int drive(PhysicsWorld& w, FixedStepClock& clock, int frames, FrameTimes dt) {
    int most = 0;
    std::vector<BodyInstance> view;
    for (int f = 0; f < frames; ++f) {
        const int steps = clock.advance(dt(f));
        most = std::max(most, steps);
        for (int i = 0; i < steps; ++i) w.step();
        const double alpha = clock.alpha();
        EXPECT_TRUE(alpha >= 0 && alpha < 1) << f;
        w.interpolate(alpha, &view);
    }
    return most;
}

// The world a run without stalls reaches after the same number of steps.
void expect_same_as_smooth_run(const PhysicsWorld& stalled, const PhysicsDesc& d) {
    PhysicsWorld smooth;
    init_or_fail(smooth, d);
    for (std::uint64_t i = 0; i < stalled.stats().steps; ++i) smooth.step();
    std::vector<double> a, b;
    stalled.snapshot(&a);
    smooth.snapshot(&b);
    EXPECT_EQ(a, b);
}
} // namespace

TEST(Stalls, FiveSecondHitchDropsTimeAndNothingElse) {
    // A 5 s frame in the middle of a 60 fps run: capped at max_steps, the
    // rest dropped. Afterwards the world is exactly the world of a run that
    // took the same number of steps without any hitch.
    PhysicsWorld stalled;
    init_or_fail(stalled, demo_desc(100));
    FixedStepClock clock(120, 16);
    const int most = drive(stalled, clock, 400, [](int f) { return f == 150 ? 5.0 : 1.0 / 60.0; });
    EXPECT_EQ(most, 16);
    EXPECT_NEAR(clock.dropped_seconds(), 5.0 - 16.0 / 120.0, 1e-9);
    EXPECT_EQ(stalled.stats().steps, 399u * 2 + 16);
    expect_same_as_smooth_run(stalled, demo_desc(100));
    expect_clean(stalled, 0.03);
}

TEST(Stalls, RandomFrameTimesUpToHalfASecond) {
    PhysicsWorld jittery;
    init_or_fail(jittery, demo_desc(50));
    FixedStepClock clock(120, 16);
    Rng rng(77);
    const int most = drive(jittery, clock, 600, [&](int) { return double(rng.uniform()) * 0.5; });
    EXPECT_LE(most, 16);
    EXPECT_GT(clock.dropped_seconds(), 0.0);
    expect_same_as_smooth_run(jittery, demo_desc(50));
    expect_clean(jittery, 0.03);
}

TEST(Crowd, ThousandTribbles) {
    PhysicsWorld w;
    init_or_fail(w, demo_desc(1000));
    for (int i = 0; i < steps_for(w, 6.0); ++i) w.step(); // the drop, the pile, its first jumps
    expect_clean(w, 0.03);
    RecordProperty("max_penetration_mm", std::to_string(w.stats().max_penetration * 1000));
}

namespace {
// 20 simulated seconds of jumping tribbles with radii in [lo, hi] metres.
void expect_clean_with_radii(int tribbles, float lo, float hi, std::uint64_t min_jumps) {
    PhysicsDesc d = demo_desc(tribbles);
    d.material.radius_min = lo;
    d.material.radius_max = hi;
    PhysicsWorld w;
    init_or_fail(w, d);
    for (int i = 0; i < steps_for(w, 20.0); ++i) w.step();
    expect_clean(w, 0.03);
    EXPECT_GE(w.stats().jumps, min_jumps);
}
} // namespace

TEST(Extremes, TinyRadii) { expect_clean_with_radii(400, 0.02f, 0.03f, 400); } // 4 cm balls, 5 m/s: CCD's range

TEST(Extremes, LargeRadii) { expect_clean_with_radii(30, 1.2f, 1.5f, 1); } // 3 m balls in a 12 m room under the 8 m lid

TEST(Extremes, JumpImpulseHundredTimesTheDefault) {
    // Take-off at 300..550 m/s: several metres a step, through any tribble
    // in the way unless CCD clamps the motion. Penetration is not bounded
    // here (a CCD clamp may still end a step inside a neighbour).
    PhysicsDesc d = demo_desc(200);
    d.jumps.scale = 100;
    PhysicsWorld w;
    init_or_fail(w, d);
    for (int i = 0; i < steps_for(w, 20.0); ++i) {
        w.step();
        ASSERT_EQ(w.stats().escaped, 0u) << i;
    }
    expect_clean(w, 1e9);
    EXPECT_GT(w.stats().max_speed, 250.0); // the jumps were that strong
    EXPECT_GT(w.stats().ccd_bodies, 0u);   // and CCD had to act
    EXPECT_GT(w.stats().jumps, 200u);
}

TEST(Allocation, StepPathAllocatesNothing) {
    btAlignedAllocSetCustom(counting_bullet_alloc, counting_bullet_free);
    {
        PhysicsWorld w;
        init_or_fail(w, demo_desc(200));
        std::vector<BodyInstance> view;
        // Warm-up: Bullet's pair cache and solver arrays grow to the scene.
        for (int i = 0; i < steps_for(w, 20.0); ++i) w.step();
        w.interpolate(0.5, &view);
        const long news = g_news, bullet = g_bullet_allocs;
        for (int frame = 0; frame < 600; ++frame) { // 10 s of 60 fps frames
            w.set_beat_energy(float(frame % 60) / 60.0f);
            w.step();
            w.step();
            w.interpolate(0.25, &view);
        }
        EXPECT_EQ(g_news - news, 0) << "operator new in the step or interpolation path";
        RecordProperty("bullet_allocations", std::to_string(g_bullet_allocs - bullet));
        // What is left is amortised: a solver array doubling to a new peak
        // number of contacts, a handful of times in 1200 steps.
        EXPECT_LE(g_bullet_allocs - bullet, 16) << "Bullet kept allocating after its warm-up";
    }
    btAlignedAllocSetCustom(nullptr, nullptr);
}
