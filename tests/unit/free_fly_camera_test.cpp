#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "camera/free_fly_camera.h"
#include "core/rng.h"

using namespace tribbles;

namespace {

// Flies `frames` frames whose controls and frame time `next(rng, &dt)` draws,
// and checks after each that the horizon stays level (no roll), the view is
// never upside down (pitch stops short of vertical) and the basis stays unit
// length and finite.
template <class Next>
void fly_randomly(std::uint64_t seed, int frames, Next next) {
    FreeFlyCamera cam;
    Rng rng(seed);
    for (int i = 0; i < frames; ++i) {
        double dt = 0;
        const FlyControls c = next(rng, &dt);
        cam.update(c, dt);
        const glm::mat4 v = cam.view_matrix();
        const glm::vec3 right(v[0][0], v[1][0], v[2][0]), up(v[0][1], v[1][1], v[2][1]);
        ASSERT_NEAR(right.y, 0.0f, 1e-5f) << "the horizon tilted at frame " << i;
        ASSERT_GT(up.y, 0.0f) << "upside down at frame " << i;
        ASSERT_NEAR(glm::length(cam.forward()), 1.0f, 1e-5f) << i;
        ASSERT_TRUE(std::isfinite(cam.yaw) && std::isfinite(cam.pitch)) << i;
    }
}

} // namespace

TEST(FreeFlyCamera, PitchIsClampedShortOfVertical) {
    FreeFlyCamera cam;
    FlyControls c;
    c.look = glm::vec2(0, -1e6f); // far past straight up
    cam.update(c, 0.016);
    EXPECT_LE(cam.pitch, FreeFlyCamera::kMaxPitch);
    EXPECT_LT(std::fabs(cam.forward().y), 1.0f);
    c.look = glm::vec2(0, 1e6f);
    cam.update(c, 0.016);
    EXPECT_GE(cam.pitch, -FreeFlyCamera::kMaxPitch);
}

TEST(FreeFlyCamera, NeverRollsAfterManyRandomMouseMoves) {
    fly_randomly(7, 20000, [](Rng& rng, double* dt) {
        FlyControls c;
        c.look = glm::vec2(rng.uniform(-400, 400), rng.uniform(-400, 400));
        *dt = 0.016;
        return c;
    });
}

TEST(FreeFlyCamera, SpeedDoesNotDependOnFrameRate) {
    FlyControls forward;
    forward.move.z = 1;
    FreeFlyCamera at30, at240;
    for (int i = 0; i < 30; ++i) at30.update(forward, 1.0 / 30);
    for (int i = 0; i < 240; ++i) at240.update(forward, 1.0 / 240);
    EXPECT_NEAR(glm::distance(at30.position, at240.position), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::distance(at30.position, FreeFlyCamera().position), at30.speed, 1e-3f);
}

TEST(FreeFlyCamera, DiagonalsAreNotFaster) {
    FlyControls diagonal;
    diagonal.move = glm::vec3(1, 1, 1);
    FreeFlyCamera cam;
    cam.pitch = 0; // level: right, up and forward are orthonormal
    const glm::vec3 start = cam.position;
    cam.update(diagonal, 1.0);
    EXPECT_NEAR(glm::distance(start, cam.position), 0.25f * cam.speed, 1e-4f); // dt capped at 0.25 s
}

TEST(FreeFlyCamera, StaysFiniteOverHoursAndBogusInput) {
    FreeFlyCamera cam;
    FlyControls c;
    c.look = glm::vec2(3.7f, 0.0f);
    for (int i = 0; i < 60 * 60 * 60; ++i) cam.update(c, 1.0 / 60); // an hour of turning
    EXPECT_LE(std::fabs(cam.yaw), float(M_PI) + 1e-3f);
    c.look = glm::vec2(NAN, INFINITY);
    c.move = glm::vec3(NAN, 0, INFINITY);
    cam.update(c, NAN);
    cam.update(c, 1e30);
    EXPECT_TRUE(std::isfinite(cam.yaw) && std::isfinite(cam.pitch));
    EXPECT_TRUE(std::isfinite(cam.position.x) && std::isfinite(cam.position.y) && std::isfinite(cam.position.z));
}

TEST(FlyControls, KeysMapToMovement) {
    InputFrame in;
    in.held[int(Key::W)] = true;
    in.held[int(Key::Q)] = true;
    in.held[int(Key::A)] = true;
    in.held[int(Key::Shift)] = true;
    in.mouse_dx = 5;
    const FlyControls c = fly_controls_from_input(in);
    EXPECT_EQ(c.move, glm::vec3(-1, 1, 1));
    EXPECT_TRUE(c.fast);
    EXPECT_EQ(c.look.x, 5.0f);
}

TEST(FreeFlyCamera, NoRollAndUnitBasisWhileFlyingWithJitteryFrames) {
    // Mouse, keys and frame times all random, as in a window under load.
    fly_randomly(21, 50000, [](Rng& rng, double* dt) {
        FlyControls c;
        c.look = glm::vec2(rng.uniform(-300, 300), rng.uniform(-300, 300));
        c.move = glm::vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        c.fast = rng.uniform() < 0.3f;
        *dt = rng.uniform(0.0f, 0.1f);
        return c;
    });
}

TEST(FreeFlyCamera, FastAndTurningAreFrameRateIndependentToo) {
    // Shift, and flying while turning at a steady mouse rate (pixels per
    // second): 30 and 240 fps end up at the same place and heading.
    auto fly = [](int fps) {
        FreeFlyCamera cam;
        FlyControls c;
        c.move = glm::vec3(0.3f, 0, 1);
        c.fast = true;
        c.look = glm::vec2(240.0f / fps, 0); // 240 px per second
        for (int i = 0; i < 2 * fps; ++i) cam.update(c, 1.0 / fps);
        return cam;
    };
    const FreeFlyCamera a = fly(30), b = fly(240);
    EXPECT_NEAR(a.yaw, b.yaw, 1e-4f);
    // Turning while moving follows an arc; a coarser step cuts it a little.
    EXPECT_LT(glm::distance(a.position, b.position), 0.05f * glm::distance(a.position, FreeFlyCamera().position));
}

TEST(FreeFlyCamera, SetPoseTakesOverAViewAndRejectsGarbage) {
    FreeFlyCamera cam;
    cam.set_pose({{1, 2, 3}, 7.0f, 3.0f});
    EXPECT_EQ(cam.position, glm::vec3(1, 2, 3));
    EXPECT_NEAR(cam.yaw, 7.0f - 2 * float(M_PI), 1e-5f);
    EXPECT_EQ(cam.pitch, FreeFlyCamera::kMaxPitch);
    cam.set_pose({{NAN, 0, 0}, NAN, NAN});
    EXPECT_EQ(cam.position, glm::vec3(1, 2, 3));
    EXPECT_TRUE(std::isfinite(cam.yaw) && std::isfinite(cam.pitch));
}
