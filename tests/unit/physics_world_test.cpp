// The Bullet world in short runs: interpolation, velocity history, beat
// energy, sleeping, the special tribble pushing the crowd, stats. The long and
// stressful runs are in physics_stress_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "physics/physics_world.h"

using namespace tribbles;

namespace {

PhysicsDesc desc(int tribbles, bool jumps = true, bool scripted = true) {
    PhysicsDesc d;
    d.tribbles = tribbles;
    if (!jumps) d.jumps.scale = 0;
    if (scripted) d.scripted = default_scripted_path(d.room);
    return d;
}

void init_or_fail(PhysicsWorld& w, const PhysicsDesc& d) {
    std::string error;
    ASSERT_TRUE(w.init(d, &error)) << error;
}

void run(PhysicsWorld& w, double seconds) {
    const int steps = int(std::lround(seconds / w.step_seconds()));
    for (int i = 0; i < steps; ++i) w.step();
}

} // namespace

TEST(PhysicsWorld, BadPathIsAnErrorNotACrash) {
    PhysicsDesc d = desc(10);
    d.scripted->control_points[1] = {100, 0.42f, 0};
    PhysicsWorld w;
    std::string error;
    EXPECT_FALSE(w.init(d, &error));
    EXPECT_NE(error.find("special tribble"), std::string::npos) << error;
}

TEST(PhysicsWorld, CountsAndPrecision) {
    PhysicsWorld w;
    init_or_fail(w, desc(30));
    EXPECT_EQ(w.tribble_count(), 30);
    EXPECT_EQ(w.body_count(), 31); // the special tribble comes last
    EXPECT_EQ(w.body(30).mass, 0.0);
    EXPECT_STREQ(PhysicsWorld::precision(), TRIBBLES_TEST_DOUBLE ? "double" : "float");
    for (int i = 0; i < 30; ++i) {
        const BodyState b = w.body(i);
        EXPECT_NEAR(b.mass, 80.0 * 4.0 / 3.0 * M_PI * std::pow(b.radius, 3), 1e-6 * b.mass); // mass matches size
    }
    PhysicsWorld none;
    init_or_fail(none, desc(0, true, false));
    run(none, 0.1);
    EXPECT_EQ(none.body_count(), 0);
}

TEST(PhysicsWorld, InterpolationBlendsTheLastTwoSteps) {
    PhysicsWorld w;
    init_or_fail(w, desc(40));
    run(w, 1.0);
    std::vector<glm::dvec3> before(40);
    for (int i = 0; i < 40; ++i) before[std::size_t(i)] = w.body(i).position;
    w.step();
    std::vector<BodyInstance> at0, at1, half;
    w.interpolate(0.0, &at0);
    w.interpolate(1.0, &at1);
    w.interpolate(0.5, &half);
    ASSERT_EQ(at0.size(), 41u);
    for (int i = 0; i < 40; ++i) {
        const glm::dvec3 now = w.body(i).position;
        EXPECT_LT(glm::length(glm::dvec3(at0[i].position) - before[std::size_t(i)]), 1e-5) << i;
        EXPECT_LT(glm::length(glm::dvec3(at1[i].position) - now), 1e-5) << i;
        EXPECT_LT(glm::length(glm::dvec3(half[i].position) - (before[std::size_t(i)] + now) * 0.5), 1e-5) << i;
        EXPECT_NEAR(glm::length(half[i].orientation), 1.0f, 1e-5f);
        EXPECT_EQ(at1[i].id, std::uint32_t(i));
        EXPECT_FLOAT_EQ(at1[i].radius, float(w.body(i).radius));
    }
    // Same capacity, no reallocation: the frame path keeps its storage.
    const BodyInstance* storage = at1.data();
    w.interpolate(0.3, &at1);
    EXPECT_EQ(at1.data(), storage);
}

TEST(PhysicsWorld, VelocityMeanIsTheMeanOfTheLastTwentySteps) {
    PhysicsWorld w;
    init_or_fail(w, desc(60));
    std::vector<std::vector<glm::vec3>> samples(61);
    for (int s = 0; s < 240; ++s) {
        w.step();
        for (int i = 0; i < 61; ++i) samples[std::size_t(i)].push_back(glm::vec3(w.body(i).velocity));
    }
    int moving = 0;
    for (int i = 0; i < 61; ++i) {
        glm::vec3 mean(0);
        for (int k = 0; k < 20; ++k) mean += samples[std::size_t(i)][samples[std::size_t(i)].size() - 1 - std::size_t(k)];
        mean /= 20.0f;
        EXPECT_LT(glm::length(w.velocity_mean(i) - mean), 1e-4f) << i;
        moving += glm::length(mean) > 0.1f;
    }
    EXPECT_GT(moving, 3); // jumps and the special tribble are under way: it is not all zeros
    std::vector<BodyInstance> view;
    w.interpolate(1.0, &view);
    EXPECT_EQ(view[7].velocity_mean, w.velocity_mean(7));
}

TEST(PhysicsWorld, StrongBeatsMakeJumpsHarder) {
    // The first jumps of each tribble use the same random draws in both
    // worlds; at full beat energy each starts 1.6 times as fast (beat_boost
    // 0.6), so it carries 2.56 times the kinetic energy.
    double per_jump[2];
    for (int loud = 0; loud < 2; ++loud) {
        PhysicsWorld w;
        init_or_fail(w, desc(50, true, false));
        w.set_beat_energy(loud ? 1.0f : 0.0f);
        run(w, 1.0);
        ASSERT_GT(w.stats().jumps, 5u);
        per_jump[loud] = w.injected_energy() / double(w.stats().jumps);
    }
    EXPECT_NEAR(per_jump[1] / per_jump[0], 2.56, 0.15);
    PhysicsWorld w;
    init_or_fail(w, desc(5));
    w.set_beat_energy(std::nanf("")); // ignored, not propagated
    run(w, 4.0);
    EXPECT_EQ(w.stats().nan_count, 0u);
}

TEST(PhysicsWorld, TribblesAtRestFallAsleep) {
    PhysicsWorld w;
    init_or_fail(w, desc(24, false, false));
    run(w, 5.0);
    for (int i = 0; i < 24; ++i) EXPECT_FALSE(w.body(i).awake) << i;
    // Asleep means skipped: the last steps found nobody awake.
    const double awake_before = w.stats().awake_sum;
    run(w, 1.0);
    EXPECT_EQ(w.stats().awake_sum, awake_before);

    PhysicsDesc d = desc(24, false, false);
    d.sleeping = false;
    PhysicsWorld insomniac;
    init_or_fail(insomniac, d);
    run(insomniac, 5.0);
    for (int i = 0; i < 24; ++i) EXPECT_TRUE(insomniac.body(i).awake) << i;
}

TEST(PhysicsWorld, SleepersJumpWhenTheirTimeComes) {
    PhysicsDesc d = desc(10, true, false);
    d.jumps.first_max = 4.0f;
    PhysicsWorld w;
    init_or_fail(w, d);
    run(w, 12.0);
    EXPECT_GE(w.stats().jumps, 20u); // everyone jumped, more than once, asleep or not
}

TEST(PhysicsWorld, SpecialTribbleFollowsItsPathAndPushesTheCrowd) {
    PhysicsWorld alone;
    init_or_fail(alone, desc(0));
    run(alone, 2.0);
    const BodyState s = alone.body(0);
    const ScriptedPathDesc path = default_scripted_path(Room{});
    EXPECT_NEAR(glm::length(s.velocity), path.speed, 0.05); // Bullet sees the scripted motion as velocity
    EXPECT_NEAR(s.position.y, path.radius, 1e-4);

    // No jumps: whatever moves more than settling does was pushed.
    double pushed[2];
    for (int scripted = 0; scripted < 2; ++scripted) {
        PhysicsWorld w;
        init_or_fail(w, desc(150, false, scripted != 0));
        std::vector<glm::dvec3> start;
        run(w, 1.0);
        for (int i = 0; i < 150; ++i) start.push_back(w.body(i).position);
        run(w, 15.0);
        pushed[scripted] = 0;
        for (int i = 0; i < 150; ++i)
            pushed[scripted] = std::max(pushed[scripted], glm::length(w.body(i).position - start[std::size_t(i)]));
    }
    EXPECT_LT(pushed[0], 0.05);
    EXPECT_GT(pushed[1], 0.5);
}

TEST(PhysicsWorld, StatsJsonHasTheSpecKeys) {
    PhysicsWorld w;
    init_or_fail(w, desc(20));
    run(w, 0.5);
    JsonWriter j;
    j.begin_object();
    w.write_stats(j);
    j.end_object();
    for (const char* key : {"\"steps\": 60,", "\"step_ms_median\": ", "\"nan_count\": 0,", "\"escaped\": 0,",
                            "\"max_penetration\": ", "\"max_speed\": ", "\"precision\": ", "\"tribbles\": 20,"})
        EXPECT_NE(j.str().find(key), std::string::npos) << key << " in " << j.str();
    EXPECT_GT(w.stats().step_ms.quantile(0.5), 0.0);
}
