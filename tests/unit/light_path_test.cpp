// The travelling light: finite, unit, above the horizon and smooth over very
// long clocks; reaches the zenith and grazing angles and sweeps the horizon;
// pinned angles give the asked direction.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/finite.h"
#include "light/light_path.h"

using namespace tribbles;

namespace {

float angle_between(const glm::vec3& a, const glm::vec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

void expect_sane(const LightSample& s, double t) {
    ASSERT_TRUE(finite(s.direction) && finite(s.marker) && finite(s.color) && finite(s.ambient)) << "t=" << t;
    ASSERT_NEAR(glm::length(s.direction), 1.0f, 1e-5f) << "t=" << t;
    ASSERT_GT(s.direction.y, std::sin(glm::radians(5.0f))) << "below 5 degrees at t=" << t;
    ASSERT_GT(s.color.r, 0.0f);
    ASSERT_GT(s.ambient.b, 0.0f);
}

// One loop lasts 60 s at 1 loop per minute.
constexpr double kLoop = 60.0;

} // namespace

TEST(LightPath, FiniteUnitAndAboveTheHorizonForTenHours) {
    LightPath light;
    for (double t = 0; t < 10 * 3600.0; t += 0.37) expect_sane(light.at(t), t);
}

TEST(LightPath, SmoothAfterHoursAsInTheFirstMinute) {
    LightPath light;
    const double dt = 1.0 / 60;
    // Largest turn per frame and largest change of turn in the first loop...
    float max_step = 0, max_jerk = 0;
    for (double t = 0; t < kLoop; t += dt) {
        const glm::vec3 a = light.at(t).direction, b = light.at(t + dt).direction, c = light.at(t + 2 * dt).direction;
        max_step = std::max(max_step, angle_between(a, b));
        max_jerk = std::max(max_jerk, glm::length((c - b) - (b - a)));
    }
    EXPECT_GT(max_step, 0.0f);
    EXPECT_LT(max_step, glm::radians(1.0f)) << "the light jumps more than a degree per frame";
    // ...bound every frame after hundreds of hours (no float time anywhere).
    for (double hours : {1.0, 10.0, 100.0, 1000.0}) {
        for (double t = hours * 3600; t < hours * 3600 + kLoop; t += dt) {
            const glm::vec3 a = light.at(t).direction, b = light.at(t + dt).direction,
                            c = light.at(t + 2 * dt).direction;
            ASSERT_LE(angle_between(a, b), max_step * 1.05f + 1e-6f) << "t=" << t;
            ASSERT_LE(glm::length((c - b) - (b - a)), max_jerk * 1.5f + 1e-6f) << "t=" << t;
        }
    }
}

TEST(LightPath, RepeatsEveryLoop) {
    LightPath light;
    for (double t = 0.3; t < 200; t += 7.1)
        EXPECT_LT(glm::distance(light.at(t).direction, light.at(t + 5 * kLoop).direction), 1e-4f) << t;
}

TEST(LightPath, PassesTheZenithAndGrazesTheHorizon) {
    LightPath light;
    float lowest = 90, highest = 0;
    for (double t = 0; t < kLoop; t += 0.005) {
        const float e = glm::degrees(light.at(t).elevation);
        lowest = std::min(lowest, e);
        highest = std::max(highest, e);
    }
    EXPECT_GT(highest, 89.9f) << "the path is meant to go straight overhead";
    EXPECT_GT(lowest, 6.0f);
    EXPECT_LT(lowest, 12.0f) << "the path is meant to reach grazing angles";
}

TEST(LightPath, SweepsMostOfTheHorizon) {
    LightPath light;
    std::set<int> sectors; // 10-degree compass sectors the low light passes through
    for (double t = 0; t < kLoop; t += 0.01) {
        const LightSample s = light.at(t);
        if (s.elevation < glm::radians(60.0f)) sectors.insert(int(glm::degrees(s.azimuth) / 10) % 36);
    }
    EXPECT_GE(sectors.size(), 27u) << "the light should come from at least 270 degrees of the horizon";
}

TEST(LightPath, MarkerSitsWhereTheLightComesFrom) {
    LightPath light;
    for (double t = 0; t < kLoop; t += 1.3) {
        const LightSample s = light.at(t);
        EXPECT_LT(glm::distance(glm::normalize(s.marker), s.direction), 1e-5f);
        EXPECT_GT(glm::length(s.marker), 5.0f) << "the marker should stay outside the tribbles' reach";
    }
}

TEST(LightPath, SpeedScalesTheClock) {
    LightPath slow, fast;
    LightPathDesc d;
    d.loops_per_minute = 2.0;
    fast.configure(d);
    for (double t = 0; t < 30; t += 1.7) EXPECT_LT(glm::distance(fast.at(t).direction, slow.at(2 * t).direction), 1e-5f);
    d.loops_per_minute = 0;
    fast.configure(d);
    EXPECT_LT(glm::distance(fast.at(0).direction, fast.at(1e6).direction), 1e-6f) << "speed 0 holds the light";
}

TEST(LightPath, PinnedAnglesGiveThatDirection) {
    LightPath light;
    LightPathDesc d;
    d.pinned = true;
    d.pinned_azimuth_deg = 90;
    d.pinned_elevation_deg = 30;
    light.configure(d);
    const glm::vec3 want(std::cos(glm::radians(30.0f)), 0.5f, 0);
    for (double t : {0.0, 17.0, 1e7}) EXPECT_LT(glm::distance(light.at(t).direction, want), 1e-5f);
    EXPECT_NEAR(glm::degrees(light.at(0).azimuth), 90.0f, 1e-3f);
    EXPECT_NEAR(glm::degrees(light.at(0).elevation), 30.0f, 1e-3f);
    // Compass convention: 0 shines from -z; 90 degrees up is straight overhead.
    EXPECT_LT(glm::distance(LightPath::from_angles(0, 0).direction, glm::vec3(0, 0, -1)), 1e-6f);
    EXPECT_LT(glm::distance(LightPath::from_angles(123, 90).direction, glm::vec3(0, 1, 0)), 1e-6f);
}

TEST(LightPath, AbsurdInputStaysFinite) {
    LightPath light;
    for (double t : {double(NAN), double(INFINITY), -double(INFINITY), -1e15, 1e300, -0.0})
        expect_sane(light.at(t), t);
    LightPathDesc d;
    d.loops_per_minute = 1e308;
    light.configure(d);
    expect_sane(light.at(1e10), 1e10);
    for (float a : {float(NAN), 1e30f, -720.0f})
        for (float e : {float(NAN), -5.0f, 0.0f, 90.0f, 1e9f}) {
            const LightSample s = LightPath::from_angles(a, e);
            ASSERT_TRUE(finite(s.direction) && finite(s.marker) && finite(s.color)) << a << " " << e;
            ASSERT_NEAR(glm::length(s.direction), 1.0f, 1e-5f);
        }
}

TEST(LightPath, SpendsMostOfTheLoopWellAboveTheHorizon) {
    // Grazing light is dramatic but darkens the room: a quarter of the loop
    // or so, not more.
    LightPath light;
    int low = 0, samples = 0;
    for (double t = 0; t < kLoop; t += 0.01, ++samples) low += light.at(t).elevation < glm::radians(15.0f);
    EXPECT_GT(low, samples / 10);
    EXPECT_LT(low, samples * 3 / 10);
}
