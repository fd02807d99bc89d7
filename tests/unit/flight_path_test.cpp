// The camera flight and the special tribble's loop as they ship: the curves
// close, are C2, are travelled at constant speed, keep clear of the walls,
// and the flight's look-at is smooth and deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "camera/flight_camera.h"

using namespace tribbles;

namespace {

float distance_to_box(const glm::vec3& p, const Box& b) {
    return glm::length(glm::max(glm::abs(p - b.center) - b.half_extents, glm::vec3(0)));
}

float angle_between(const glm::vec3& a, const glm::vec3& b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

void expect_closed_c2(const ClosedBSpline& s) {
    EXPECT_LT(glm::distance(s.position(0), s.position(s.segments())), 1e-4f);
    const double e = 1e-7;
    for (int i = 0; i < s.segments(); ++i) {
        EXPECT_LT(glm::distance(s.position(i - e), s.position(i + e)), 1e-4f) << "joint " << i;
        EXPECT_LT(glm::distance(s.derivative(i - e), s.derivative(i + e)), 1e-4f) << "joint " << i;
        EXPECT_LT(glm::distance(s.second_derivative(i - e), s.second_derivative(i + e)), 1e-3f) << "joint " << i;
    }
}

} // namespace

TEST(FlightPath, BothCurvesCloseAndAreC2AtEveryJoint) {
    const Room room;
    expect_closed_c2(camera_flight_motion(room).path);
    expect_closed_c2(special_tribble_motion(room).path);
}

TEST(FlightPath, LoopsInTheFlightPeriod) {
    const Room room;
    const PathMotion eye = camera_flight_motion(room), special = special_tribble_motion(room);
    EXPECT_NEAR(eye.period(), kFlightPeriodSeconds, 1e-9);
    EXPECT_NEAR(special.period(), kFlightPeriodSeconds, 1e-9);
    for (double t : {0.0, 3.3, 17.9, 35.99}) {
        EXPECT_LT(glm::distance(eye.position(t), eye.position(t + kFlightPeriodSeconds)), 1e-4f) << t;
        EXPECT_LT(glm::distance(special.position(t), special.position(t + 3 * kFlightPeriodSeconds)), 1e-4f) << t;
    }
}

TEST(FlightPath, EyeMovesAtConstantSpeedWithinOnePercent) {
    const PathMotion eye = camera_flight_motion(Room());
    const double dt = 1.0 / 240;
    for (double t = 0; t < eye.period(); t += dt) {
        const double moved = glm::distance(eye.position(t), eye.position(t + dt));
        ASSERT_NEAR(moved / (eye.speed * dt), 1.0, 0.01) << "at t = " << t;
    }
    EXPECT_GT(eye.speed, 1.0);
    EXPECT_LT(eye.speed, 3.0); // a flight, not a rollercoaster
}

TEST(FlightPath, VelocityIsTheSpeedAlongTheTangent) {
    const PathMotion eye = camera_flight_motion(Room());
    const double h = 1e-3;
    for (double t = 0.1; t < eye.period(); t += 1.7) {
        const glm::vec3 finite_difference = (eye.position(t + h) - eye.position(t - h)) / float(2 * h);
        EXPECT_LT(glm::distance(eye.velocity(t), finite_difference), 0.02f * float(eye.speed)) << t;
    }
}

TEST(FlightPath, GoesThroughTheRoomAndOverTheWallsWithoutTouchingThem) {
    const Room room;
    const std::vector<Box> boxes = room.boxes();
    const PathMotion eye = camera_flight_motion(room);
    float clearance = 1e9f, lowest = 1e9f;
    int inside = 0, outside = 0;
    for (double t = 0; t < eye.period(); t += 0.01) {
        const glm::vec3 p = eye.position(t);
        for (const Box& b : boxes) clearance = std::min(clearance, distance_to_box(p, b));
        lowest = std::min(lowest, p.y);
        if (room.contains(p, -0.5f)) ++inside;
        else ++outside;
        ASSERT_LT(p.y, room.lid_height) << t;
    }
    EXPECT_GT(clearance, 0.9f); // the near plane is 0.05 m: walls never cut into the view
    EXPECT_GT(lowest, 1.2f);    // above the tribbles' heads
    EXPECT_GT(inside, 1000);    // through the room...
    EXPECT_GT(outside, 1000);   // ...and around it
}

TEST(FlightPath, LookAtIsSmoothAndNeverTooClose) {
    const FlightCamera flight{Room()};
    const double dt = 1.0 / 240;
    CameraPose previous = flight.pose_at(0);
    float fastest = 0, nearest = 1e9f;
    for (double t = dt; t <= kFlightPeriodSeconds; t += dt) {
        const CameraPose p = flight.pose_at(t);
        fastest = std::max(fastest, angle_between(pose_forward(p), pose_forward(previous)) / float(dt));
        nearest = std::min(nearest, glm::distance(p.position, flight.look_target(t)));
        ASSERT_GT(p.pitch, -0.8f) << t; // never looks steeply down...
        ASSERT_LT(p.pitch, 0.0f) << t;  // ...and always down at the floor
        previous = p;
    }
    EXPECT_LT(fastest, 0.9f); // rad/s: a pan, never a whip
    EXPECT_GT(nearest, 3.3f);
}

TEST(FlightPath, LooksAtTheSpecialTribble) {
    const FlightCamera flight{Room()};
    const PathMotion special = special_tribble_motion(Room());
    for (double t = 0; t < kFlightPeriodSeconds; t += 0.5) {
        const CameraPose p = flight.pose_at(t);
        EXPECT_LT(angle_between(pose_forward(p), special.position(t) - p.position), 0.01f) << t;
    }
}

TEST(FlightPath, IsAPureFunctionOfTime) {
    const FlightCamera a{Room()}, b{Room()};
    // Evaluated in another order, by another instance: the same bits.
    for (double t : {7.25, 0.0, 35.5, 1e5, 3.0}) {
        const CameraPose pa = a.pose_at(t);
        const CameraPose pb = b.pose_at(t);
        EXPECT_EQ(pa.position, pb.position);
        EXPECT_EQ(pa.yaw, pb.yaw);
        EXPECT_EQ(pa.pitch, pb.pitch);
    }
}

TEST(FlightPath, FiniteAndOnScheduleAfterDays) {
    const FlightCamera flight{Room()};
    const double days = 3 * 86400.0;
    const double t = std::round(days / kFlightPeriodSeconds) * kFlightPeriodSeconds + 5.0;
    const CameraPose late = flight.pose_at(t), early = flight.pose_at(5.0);
    EXPECT_LT(glm::distance(late.position, early.position), 1e-3f);
    for (double bogus : {double(NAN), double(INFINITY), -double(INFINITY), -1e300}) {
        const CameraPose p = flight.pose_at(bogus);
        EXPECT_TRUE(std::isfinite(p.position.x + p.position.y + p.position.z + p.yaw + p.pitch));
    }
}

TEST(SpecialTribblePath, RollsOnTheFloorClearOfTheWalls) {
    const Room room;
    const float r = kSpecialTribbleRadius;
    const PathMotion m = special_tribble_motion(room, r);
    float wall = 1e9f, tightest = 1e9f;
    for (double t = 0; t < m.period(); t += 0.01) {
        const glm::vec3 p = m.position(t);
        ASSERT_NEAR(p.y, r, 1e-5f); // resting on the floor
        wall = std::min({wall, room.half_width - std::fabs(p.x), room.half_depth - std::fabs(p.z)});
        // Radius of curvature |v|^3 / |v x a| (in the spline parameter).
        const double u = m.parameter(t);
        const glm::vec3 d = m.path.derivative(u), dd = m.path.second_derivative(u);
        const float cross = glm::length(glm::cross(d, dd));
        if (cross > 0) tightest = std::min(tightest, std::pow(glm::length(d), 3.0f) / cross);
    }
    EXPECT_GT(wall - r, 1.0f);       // at least a metre of floor between it and a wall
    EXPECT_GT(tightest, 1.5f);       // turns wide (~3x its radius): it pushes the others, not spins
    EXPECT_GT(m.speed, 0.3);         // it moves...
    EXPECT_LT(m.speed, 1.5);         // ...slowly enough that bumps stay bumps
}

TEST(SpecialTribblePath, ScalesWithTheRoom) {
    Room small;
    small.half_width = 3;
    small.half_depth = 4;
    const PathMotion m = special_tribble_motion(small);
    for (double t = 0; t < m.period(); t += 0.1) EXPECT_TRUE(small.contains(m.position(t), -0.5f)) << t;
}
