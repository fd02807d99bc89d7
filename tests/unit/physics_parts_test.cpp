// The physics world's pure-logic parts, no Bullet: velocity history, step-time
// quantiles, the spawn layout, jump planning, the scripted mover.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "physics/jump_planner.h"
#include "physics/log_histogram.h"
#include "physics/scripted_mover.h"
#include "physics/spawn_layout.h"
#include "physics/velocity_history.h"

using namespace tribbles;

TEST(VelocityHistory, MeanOfTheLastTwentySamples) {
    VelocityHistory h;
    EXPECT_EQ(h.mean(), glm::vec3(0));
    for (int i = 1; i <= 5; ++i) h.push({float(i), 0, 0});
    EXPECT_FLOAT_EQ(h.mean().x, 3.0f); // fewer than 20 so far: the mean of what there is
    for (int i = 6; i <= 100; ++i) h.push({float(i), -1, 2});
    EXPECT_EQ(h.count(), 20);
    EXPECT_FLOAT_EQ(h.mean().x, 90.5f); // mean of 81..100
    EXPECT_FLOAT_EQ(h.mean().y, -1.0f);
    EXPECT_FLOAT_EQ(h.mean().z, 2.0f);
}

TEST(VelocityHistory, SleepsOnlyAfterTwentyZeros) {
    VelocityHistory h;
    h.push({3, 0, 0});
    for (int i = 0; i < 19; ++i) {
        h.push(glm::vec3(0));
        EXPECT_FALSE(h.all_zero()) << i;
    }
    EXPECT_GT(h.mean().x, 0.0f); // the 3 is still in the ring
    h.push(glm::vec3(0));
    EXPECT_TRUE(h.all_zero());
    EXPECT_EQ(h.mean(), glm::vec3(0));
}

TEST(VelocityHistory, NoDriftOverMillionsOfSamples) {
    VelocityHistory h;
    for (int i = 0; i < 3000000; ++i) h.push({i % 2 ? 1e4f : -1e4f, 0.001f, 0});
    for (int i = 0; i < 20; ++i) h.push({0.5f, 0.25f, -0.125f});
    EXPECT_EQ(h.mean(), glm::vec3(0.5f, 0.25f, -0.125f)); // exactly, not nearly
}

TEST(LogHistogram, MedianWithinTwoPercent) {
    LogHistogram h;
    std::mt19937 gen(3);
    std::lognormal_distribution<double> d(std::log(0.4), 0.5); // like step times in ms
    std::vector<double> all;
    for (int i = 0; i < 100001; ++i) {
        all.push_back(d(gen));
        h.add(all.back());
    }
    std::sort(all.begin(), all.end());
    EXPECT_NEAR(h.quantile(0.5) / all[all.size() / 2], 1.0, 0.02);
    EXPECT_NEAR(h.quantile(0.95) / all[std::size_t(0.95 * double(all.size()))], 1.0, 0.02);
    EXPECT_DOUBLE_EQ(h.max(), all.back());
    EXPECT_EQ(h.count(), all.size());
}

TEST(LogHistogram, EmptyAndOutOfRange) {
    LogHistogram h;
    EXPECT_EQ(h.quantile(0.5), 0.0);
    h.add(std::nan(""));
    EXPECT_EQ(h.count(), 0u);
    h.add(0.0);
    h.add(1e9);
    EXPECT_EQ(h.count(), 2u);
    EXPECT_GT(h.quantile(1.0), 0.0);
}

namespace {
void expect_valid_layout(const SpawnLayout& layout, int count, const Room& room, const TribbleMaterial& m) {
    ASSERT_EQ(int(layout.tribbles.size()), count);
    for (std::size_t i = 0; i < layout.tribbles.size(); ++i) {
        const SpawnedTribble& a = layout.tribbles[i];
        EXPECT_GE(a.radius, m.radius_min);
        EXPECT_LE(a.radius, m.radius_max);
        EXPECT_LE(std::fabs(a.position.x) + a.radius, room.half_width) << i;
        EXPECT_LE(std::fabs(a.position.z) + a.radius, room.half_depth) << i;
        EXPECT_GE(a.position.y - a.radius, 0.0) << i;
        EXPECT_LE(a.position.y + a.radius, layout.top + 1e-9) << i;
        for (std::size_t j = 0; j < i; ++j) {
            const SpawnedTribble& b = layout.tribbles[j];
            ASSERT_GT(glm::length(a.position - b.position), a.radius + b.radius) << i << " overlaps " << j;
        }
    }
}
} // namespace

TEST(SpawnLayout, NoOverlapInsideTheRoom) {
    const Room room;
    const TribbleMaterial m;
    for (int count : {1, 24, 200, 1000}) expect_valid_layout(spawn_tribbles(1, count, room, m), count, room, m);
}

TEST(SpawnLayout, FewTribblesStandOnTheFloorScattered) {
    const SpawnLayout layout = spawn_tribbles(5, 24, Room(), TribbleMaterial());
    glm::dvec3 mean(0);
    for (const SpawnedTribble& t : layout.tribbles) {
        EXPECT_NEAR(t.position.y - t.radius, 0.011, 1e-6); // resting a hair above the floor
        mean += t.position / 24.0;
    }
    // A random scatter over the floor, not a row from one corner.
    EXPECT_LT(std::fabs(mean.x), 2.5);
    EXPECT_LT(std::fabs(mean.z), 2.5);
}

TEST(SpawnLayout, SameSeedSameLayoutOtherSeedOther) {
    const Room room;
    const TribbleMaterial m;
    const SpawnLayout a = spawn_tribbles(9, 50, room, m), b = spawn_tribbles(9, 50, room, m),
                      c = spawn_tribbles(10, 50, room, m);
    bool differs = false;
    for (int i = 0; i < 50; ++i) {
        EXPECT_EQ(a.tribbles[i].position, b.tribbles[i].position);
        EXPECT_EQ(a.tribbles[i].radius, b.tribbles[i].radius);
        differs = differs || a.tribbles[i].position != c.tribbles[i].position;
    }
    EXPECT_TRUE(differs);
}

TEST(SpawnLayout, KeepOutSphereStaysClear) {
    const Room room;
    const TribbleMaterial m;
    const glm::dvec3 center(-3, 0.42, -3);
    const SpawnLayout layout = spawn_tribbles(2, 300, room, m, {{center, 0.6}});
    expect_valid_layout(layout, 300, room, m);
    for (const SpawnedTribble& t : layout.tribbles) EXPECT_GT(glm::length(t.position - center), 0.6 + t.radius);
}

TEST(SpawnLayout, MoreThanFitUnderTheLidReportTheirTop) {
    const Room room;
    const TribbleMaterial m;
    const SpawnLayout layout = spawn_tribbles(1, 5000, room, m);
    expect_valid_layout(layout, 5000, room, m);
    EXPECT_GT(layout.top, room.lid_height); // the world raises its lid to this
}

TEST(JumpPlanner, SameSeedSameJumpsAndIndependentStreams) {
    const JumpConfig config;
    const Room room;
    JumpPlanner a, b;
    a.init(4, 10, config);
    b.init(4, 10, config);
    for (int i = 0; i < 10; ++i) {
        EXPECT_EQ(a.next_time(i), b.next_time(i));
        EXPECT_GE(a.next_time(i), 0.2);
        EXPECT_LE(a.next_time(i), config.first_max);
    }
    // Tribble 3 jumping twice does not change what tribble 5 draws.
    a.take_off(3, 1.0, {0, 0.3, 0}, room, 0);
    a.take_off(3, 5.0, {0, 0.3, 0}, room, 0);
    EXPECT_EQ(a.take_off(5, 2.0, {0, 0.3, 0}, room, 0), b.take_off(5, 2.0, {0, 0.3, 0}, room, 0));
}

TEST(JumpPlanner, TakeOffWithinConfiguredRangesAndScheduled) {
    const JumpConfig config;
    JumpPlanner p;
    p.init(1, 200, config);
    for (int i = 0; i < 200; ++i) {
        EXPECT_FALSE(p.due(i, p.next_time(i) - 1e-6));
        EXPECT_TRUE(p.due(i, p.next_time(i)));
        const glm::dvec3 v = p.take_off(i, 10.0, {0, 0.3, 0}, Room(), 0);
        const double speed = glm::length(v), elevation = std::asin(v.y / speed);
        EXPECT_GE(speed, config.speed_min - 1e-4);
        EXPECT_LE(speed, config.speed_max + 1e-4);
        EXPECT_GE(elevation, config.elevation_min - 1e-4);
        EXPECT_LE(elevation, config.elevation_max + 1e-4);
        EXPECT_GE(p.next_time(i), 10.0 + config.interval_min);
        EXPECT_LE(p.next_time(i), 10.0 + config.interval_max);
    }
}

TEST(JumpPlanner, BeatEnergyMakesJumpsHarder) {
    JumpConfig config;
    config.beat_boost = 0.6f;
    JumpPlanner quiet, loud, clamped;
    quiet.init(2, 1, config);
    loud.init(2, 1, config);
    clamped.init(2, 1, config);
    const glm::dvec3 q = quiet.take_off(0, 1, {0, 0.3, 0}, Room(), 0.0f);
    const glm::dvec3 l = loud.take_off(0, 1, {0, 0.3, 0}, Room(), 1.0f);
    const glm::dvec3 c = clamped.take_off(0, 1, {0, 0.3, 0}, Room(), 7.0f); // clamped to 1
    EXPECT_NEAR(glm::length(l) / glm::length(q), 1.6, 1e-6); // beat_boost is a float
    EXPECT_NEAR(glm::dot(glm::normalize(l), glm::normalize(q)), 1.0, 1e-12); // same direction, harder
    EXPECT_EQ(c, l);
}

TEST(JumpPlanner, NeverJumpsIntoANearbyWallAndScaleZeroIsOff) {
    const Room room;
    JumpPlanner p;
    p.init(3, 100, JumpConfig());
    for (int i = 0; i < 100; ++i) {
        const glm::dvec3 v = p.take_off(i, 1, {room.half_width - 0.5, 0.3, -room.half_depth + 0.5}, room, 0);
        EXPECT_LE(v.x, 0.0);
        EXPECT_GE(v.z, 0.0);
    }
    JumpConfig off;
    off.scale = 0;
    p.init(3, 100, off);
    EXPECT_FALSE(p.enabled());
    EXPECT_FALSE(p.due(0, 1e9));
}

TEST(ScriptedMover, ConstantSpeedInsideTheRoomAndRolling) {
    const Room room;
    const ScriptedPathDesc path = default_scripted_path(room);
    ScriptedMover m;
    std::string error;
    ASSERT_TRUE(m.init(path, room, &error)) << error;
    const double step = path.speed / 120.0;
    glm::dvec3 last = m.position();
    for (int i = 0; i < 120 * 60; ++i) { // a minute: several laps
        m.advance(step);
        const double moved = glm::length(m.position() - last);
        ASSERT_NEAR(moved, step, step * 0.02) << i; // chord of a constant-speed arc
        EXPECT_LE(std::fabs(m.position().x) + path.radius, room.half_width);
        EXPECT_LE(std::fabs(m.position().z) + path.radius, room.half_depth);
        EXPECT_NEAR(m.position().y, path.radius, 1e-5); // on the floor
        EXPECT_NEAR(glm::length(m.orientation()), 1.0, 1e-9);
        last = m.position();
    }
    EXPECT_GE(m.distance(), 0.0);
    EXPECT_LT(m.distance(), m.length());
}

TEST(ScriptedMover, RollsWithoutSlipping) {
    const Room room;
    ScriptedPathDesc path;
    path.control_points = {{-2, 0.42f, 0}, {2, 0.42f, 0}, {2, 0.42f, 0.001f}, {-2, 0.42f, 0.001f}}; // nearly straight
    ScriptedMover m;
    std::string error;
    ASSERT_TRUE(m.init(path, room, &error));
    const glm::dquat before = m.orientation();
    const glm::dvec3 start = m.position();
    m.advance(0.01);
    // The ball turns by the distance it rolled over its radius, about the
    // horizontal axis across its motion.
    const glm::dvec3 moved(m.position().x - start.x, 0, m.position().z - start.z);
    const glm::dquat turn = m.orientation() * glm::inverse(before);
    const double angle = 2 * std::acos(std::min(1.0, std::fabs(turn.w)));
    EXPECT_NEAR(angle, glm::length(moved) / 0.42, 1e-6);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(turn.x, turn.y, turn.z)) * (turn.w < 0 ? -1.0 : 1.0);
    EXPECT_NEAR(glm::dot(axis, glm::normalize(glm::cross(glm::dvec3(0, 1, 0), moved))), 1.0, 1e-6);
}

TEST(ScriptedMover, RejectsPathsThatLeaveTheRoom) {
    const Room room;
    std::string error;
    ScriptedMover m;
    ScriptedPathDesc path = default_scripted_path(room);
    path.control_points[2].x = room.half_width; // the ball would stick into the wall
    EXPECT_FALSE(m.init(path, room, &error));
    EXPECT_NE(error.find("path point 2"), std::string::npos) << error;
    path = default_scripted_path(room);
    path.control_points[0].y = std::nanf("");
    EXPECT_FALSE(m.init(path, room, &error));
    path.control_points.resize(3);
    EXPECT_FALSE(m.init(path, room, &error));
    EXPECT_NE(error.find("at least 4"), std::string::npos);
}
