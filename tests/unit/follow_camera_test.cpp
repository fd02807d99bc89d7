// The chase camera: out of the walls whatever its tribble does, never inside
// the tribble, behind a moving one, the next tribble on request, and sane with
// one tribble, none, or tribbles that vanish.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "camera/follow_camera.h"
#include "core/rng.h"

using namespace tribbles;

namespace {

BodyInstance body(std::uint32_t id, glm::vec3 p, glm::vec3 v = glm::vec3(0), float r = 0.4f) {
    BodyInstance b{};
    b.position = p;
    b.radius = r;
    b.orientation = glm::quat(1, 0, 0, 0);
    b.color = glm::vec3(1);
    b.velocity_mean = v;
    b.id = id;
    return b;
}

float distance_to_box(const glm::vec3& p, const Box& b) {
    return glm::length(glm::max(glm::abs(p - b.center) - b.half_extents, glm::vec3(0)));
}

// Outside every box of the room by at least `margin`, and inside its interior.
void expect_clear_of_walls(const FollowCamera& cam, const Room& room, float margin, const char* where) {
    for (const Box& b : room.boxes()) ASSERT_GE(distance_to_box(cam.eye, b), margin) << where;
    ASSERT_TRUE(room.contains(cam.eye, -margin)) << where;
}

CameraPose looking_from(glm::vec3 eye, glm::vec3 at) { return look_at_pose(eye, at); }

} // namespace

TEST(FollowCamera, StaysOutOfTheWallsWhateverTheTribbleDoes) {
    const Room room;
    FollowCamera cam;
    Rng rng(11);
    std::vector<BodyInstance> bodies = {body(3, {0, 0.4f, 0})};
    cam.start(looking_from({0, 2, 5}, {0, 0, 0}), bodies, room);
    glm::vec3 v(4, 0, 3);
    for (int i = 0; i < 200000; ++i) {
        const double dt = rng.uniform(1.0f / 240, 1.0f / 15);
        BodyInstance& b = bodies[0];
        // Races into walls and corners, bounces off, hops, sometimes teleports
        // (a respawn) or slides along a wall.
        b.position += v * float(dt);
        for (int axis : {0, 2}) {
            const float half = axis == 0 ? room.half_width : room.half_depth;
            if (std::fabs(b.position[axis]) > half - b.radius) {
                b.position[axis] = std::copysign(half - b.radius, b.position[axis]);
                v[axis] = rng.uniform() < 0.3f ? 0.0f : -v[axis];
            }
        }
        b.position.y = b.radius + std::fabs(std::sin(i * 0.01f)) * rng.uniform(0, 3);
        if (rng.uniform() < 0.002f) v = glm::vec3(rng.uniform(-10, 10), 0, rng.uniform(-10, 10));
        if (rng.uniform() < 0.0005f) b.position = {rng.uniform(-5.6f, 5.6f), 0.4f, rng.uniform(-5.6f, 5.6f)};
        b.velocity_mean = v;
        cam.update(bodies, room, dt);
        expect_clear_of_walls(cam, room, cam.wall_margin - 1e-4f, "random run");
        ASSERT_GE(glm::distance(cam.eye, b.position), b.radius + cam.clearance - 1e-3f) << "inside the tribble at " << i;
        const CameraPose p = cam.pose();
        ASSERT_TRUE(std::isfinite(p.yaw) && std::isfinite(p.pitch)) << i;
    }
}

TEST(FollowCamera, InACornerTheEyeSwingsToTheRoomSide) {
    const Room room;
    FollowCamera cam;
    // Sitting in the +x +z corner, having come from the middle: "behind" is
    // the middle already; then it pushes on into the corner, "behind" points
    // back out... and the eye stays in the room, looking at it from the middle.
    std::vector<BodyInstance> bodies = {body(1, {5.5f, 0.4f, 5.5f}, {3, 0, 3})};
    cam.start(looking_from({0, 2, 0}, bodies[0].position), bodies, room);
    for (int i = 0; i < 600; ++i) cam.update(bodies, room, 1.0 / 60);
    expect_clear_of_walls(cam, room, cam.wall_margin - 1e-4f, "corner");
    EXPECT_LT(cam.eye.x, bodies[0].position.x - 1.0f);
    EXPECT_LT(cam.eye.z, bodies[0].position.z - 1.0f);
    EXPECT_GT(cam.pose().pitch, -1.0f); // a view, not a plumb line
}

TEST(FollowCamera, GoesBehindAndAboveAMovingTribble) {
    const Room room;
    FollowCamera cam;
    std::vector<BodyInstance> bodies = {body(1, {-3, 0.4f, 0}, {1.5f, 0, 0})};
    cam.start(looking_from({-3, 2, 4}, bodies[0].position), bodies, room); // starts to its side
    for (int i = 0; i < 180; ++i) {
        bodies[0].position.x += 1.5f / 60;
        cam.update(bodies, room, 1.0 / 60);
    }
    const glm::vec3 p = bodies[0].position;
    EXPECT_LT(cam.eye.x, p.x - 1.5f);                 // behind (it moves toward +x)
    EXPECT_LT(std::fabs(cam.eye.z - p.z), 1.0f);      // swung round from the side
    EXPECT_GT(cam.eye.y, p.y + 0.5f);                 // above
    EXPECT_GT(glm::dot(pose_forward(cam.pose()), glm::vec3(1, 0, 0)), 0.7f); // looking the way it goes
}

TEST(FollowCamera, SmoothingDoesNotDependOnFrameRate) {
    const Room room;
    auto run = [&](int fps) {
        FollowCamera cam;
        std::vector<BodyInstance> bodies = {body(1, {-3, 0.4f, -1}, {1.2f, 0, 0.4f})};
        cam.start(looking_from({-3, 2, 3}, bodies[0].position), bodies, room);
        for (int i = 0; i < 3 * fps; ++i) {
            bodies[0].position += bodies[0].velocity_mean / float(fps);
            cam.update(bodies, room, 1.0 / fps);
        }
        return cam.eye;
    };
    EXPECT_LT(glm::distance(run(30), run(240)), 0.05f);
}

TEST(FollowCamera, NextPicksTheNextIdAndWraps) {
    const Room room;
    FollowCamera cam;
    std::vector<BodyInstance> bodies = {body(5, {2, 0.4f, 0}), body(2, {0, 0.4f, -2}), body(9, {-2, 0.4f, 0})};
    cam.start(looking_from({0, 2, 4}, {0, 0.4f, -2}), bodies, room);
    EXPECT_EQ(cam.target_id, 2u); // the one in the middle of the view
    cam.next_target(bodies);
    EXPECT_EQ(cam.target_id, 5u);
    cam.next_target(bodies);
    EXPECT_EQ(cam.target_id, 9u);
    cam.next_target(bodies);
    EXPECT_EQ(cam.target_id, 2u); // round again
    // After a switch the eye glides over to the new tribble.
    cam.next_target(bodies);
    for (int i = 0; i < 300; ++i) cam.update(bodies, room, 1.0 / 60);
    EXPECT_LT(glm::distance(cam.look, bodies[0].position), 0.01f);
}

TEST(FollowCamera, SurvivesOneTribble) {
    const Room room;
    FollowCamera cam;
    std::vector<BodyInstance> bodies = {body(7, {1, 0.4f, 1}, {0.5f, 0, 0})};
    cam.start(looking_from({0, 2, 5}, {0, 0, 0}), bodies, room);
    for (int i = 0; i < 5; ++i) {
        cam.next_target(bodies);
        EXPECT_EQ(cam.target_id, 7u);
    }
    for (int i = 0; i < 600; ++i) cam.update(bodies, room, 1.0 / 60);
    EXPECT_TRUE(cam.has_target);
    EXPECT_LT(glm::distance(cam.look, bodies[0].position), 0.01f);
    expect_clear_of_walls(cam, room, cam.wall_margin - 1e-4f, "one tribble");
}

TEST(FollowCamera, SurvivesNoTribblesAndTribblesComingAndGoing) {
    const Room room;
    FollowCamera cam;
    std::vector<BodyInstance> none;
    cam.start(looking_from({0, 2, 5}, {0, 0, 0}), none, room);
    cam.next_target(none);
    for (int i = 0; i < 600; ++i) cam.update(none, room, 1.0 / 60);
    EXPECT_FALSE(cam.has_target);
    expect_clear_of_walls(cam, room, cam.wall_margin - 1e-4f, "empty room");
    EXPECT_LT(cam.pose().pitch, 0.0f); // looking down into the room
    // Tribbles arrive: it follows one. Its target vanishes: the next id.
    std::vector<BodyInstance> bodies = {body(4, {1, 0.4f, 0}), body(8, {-1, 0.4f, 0})};
    cam.update(bodies, room, 1.0 / 60);
    EXPECT_TRUE(cam.has_target);
    EXPECT_EQ(cam.target_id, 4u);
    bodies.erase(bodies.begin());
    cam.update(bodies, room, 1.0 / 60);
    EXPECT_EQ(cam.target_id, 8u);
    bodies.clear();
    cam.update(bodies, room, 1.0 / 60);
    EXPECT_FALSE(cam.has_target);
}

TEST(FollowCamera, BogusTribbleStaysFinite) {
    const Room room;
    FollowCamera cam;
    std::vector<BodyInstance> bodies = {body(1, {0, 0.4f, 0}, {NAN, INFINITY, 1e30f}, NAN)};
    cam.start(looking_from({0, 2, 5}, {0, 0, 0}), bodies, room);
    cam.update(bodies, room, NAN);
    cam.update(bodies, room, 1e30);
    bodies[0].position = {NAN, 0, INFINITY};
    for (int i = 0; i < 10; ++i) cam.update(bodies, room, 1.0 / 60);
    const CameraPose p = cam.pose();
    EXPECT_TRUE(std::isfinite(p.position.x + p.position.y + p.position.z + p.yaw + p.pitch));
    expect_clear_of_walls(cam, room, cam.wall_margin - 1e-4f, "bogus tribble");
}
