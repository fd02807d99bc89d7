// The camera rig driven only through InputFrame, as the platform fills it: M
// cycles the modes (and --stats lists them), N picks the next tribble, the
// free camera flies, and a switch blends without a jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "camera/camera_rig.h"
#include "core/rng.h"

using namespace tribbles;

namespace {

InputFrame press(Key k) {
    InputFrame in;
    in.pressed.push_back(k);
    return in;
}

// A few tribbles wandering in circles (velocity included), like physics would.
struct Crowd {
    std::vector<BodyInstance> bodies;
    explicit Crowd(int n) {
        for (int i = 0; i < n; ++i) {
            BodyInstance b{};
            b.radius = 0.35f;
            b.orientation = glm::quat(1, 0, 0, 0);
            b.id = std::uint32_t(i * 3 + 1);
            bodies.push_back(b);
        }
        move(0);
    }
    void move(double t) {
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            const float a = float(t) * 0.6f + float(i), r = 2.0f + float(i % 3);
            bodies[i].position = {r * std::cos(a), 0.35f, r * std::sin(a)};
            bodies[i].velocity_mean = {-r * 0.6f * std::sin(a), 0, r * 0.6f * std::cos(a)};
        }
    }
};

struct Jumps {
    float position = 0, yaw = 0, pitch = 0;
};

// Runs the rig at 60 fps, pressing M at the given frames; returns the largest
// per-frame change of the view.
Jumps largest_steps(float blend_seconds, const std::vector<int>& m_frames, int frames) {
    const Room room;
    CameraRig rig(room, CameraMode::Free);
    rig.blend_seconds = blend_seconds;
    Crowd crowd(5);
    Jumps worst;
    CameraPose last{};
    for (int f = 0; f < frames; ++f) {
        const double t = f / 60.0;
        crowd.move(t);
        InputFrame in;
        if (std::find(m_frames.begin(), m_frames.end(), f) != m_frames.end()) in.pressed.push_back(Key::M);
        rig.update(in, CameraWorld{t, &crowd.bodies}, 1.0 / 60);
        const CameraPose p = rig.pose();
        if (f > 0) {
            worst.position = std::max(worst.position, glm::distance(p.position, last.position));
            worst.yaw = std::max(worst.yaw, std::fabs(wrap_angle(p.yaw - last.yaw)));
            worst.pitch = std::max(worst.pitch, std::fabs(p.pitch - last.pitch));
        }
        last = p;
    }
    return worst;
}

} // namespace

TEST(CameraRig, MCyclesTheModesAndStatsListThemInOrder) {
    const Room room;
    CameraRig rig(room, CameraMode::Free);
    Crowd crowd(3);
    const CameraWorld world{0, &crowd.bodies};
    rig.update(InputFrame{}, world, 1.0 / 60);
    EXPECT_EQ(rig.mode(), CameraMode::Free);
    rig.update(press(Key::M), world, 1.0 / 60);
    EXPECT_EQ(rig.mode(), CameraMode::Flight);
    rig.update(press(Key::M), world, 1.0 / 60);
    EXPECT_EQ(rig.mode(), CameraMode::Follow);
    rig.update(press(Key::M), world, 1.0 / 60);
    EXPECT_EQ(rig.mode(), CameraMode::Free);
    const std::vector<CameraMode> expected = {CameraMode::Free, CameraMode::Flight, CameraMode::Follow,
                                              CameraMode::Free};
    EXPECT_EQ(rig.modes_visited(), expected);
}

TEST(CameraRig, StartsInTheModeAsked) {
    const Room room;
    CameraRig rig(room, CameraMode::Flight);
    rig.update(InputFrame{}, CameraWorld{4.5, nullptr}, 1.0 / 60);
    const CameraPose want = rig.flight().pose_at(4.5);
    EXPECT_EQ(rig.pose().position, want.position);
    EXPECT_EQ(rig.modes_visited(), std::vector<CameraMode>{CameraMode::Flight});
}

TEST(CameraRig, SwitchingBlendsWithoutAJump) {
    // Switches from free to flight, flight to follow, follow to free, and two
    // in quick succession (mid-blend). At 60 fps no frame moves the view more
    // than 12 m/s or turns it more than ~4.6 degrees.
    const std::vector<int> switches = {60, 400, 800, 1000, 1030, 1400};
    const Jumps blended = largest_steps(1.2f, switches, 1800);
    EXPECT_LT(blended.position, 0.2f);
    EXPECT_LT(blended.yaw, 0.08f);
    EXPECT_LT(blended.pitch, 0.08f);
    // The same switches as cuts do jump: the test can see a jump.
    const Jumps cut = largest_steps(0.0f, switches, 1800);
    EXPECT_GT(std::max({cut.position / 0.2f, cut.yaw / 0.08f, cut.pitch / 0.08f}), 1.0f);
}

TEST(CameraRig, BlendEndsExactlyOnTheNewMode) {
    const Room room;
    CameraRig rig(room, CameraMode::Free);
    rig.blend_seconds = 0.5f;
    double t = 0;
    rig.update(InputFrame{}, CameraWorld{t, nullptr}, 1.0 / 60);
    rig.update(press(Key::M), CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60);
    EXPECT_TRUE(rig.blending());
    const float distance = glm::distance(rig.pose().position, rig.flight().pose_at(t).position);
    int frames = 0;
    while (rig.blending() && frames < 600) {
        rig.update(InputFrame{}, CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60);
        ++frames;
    }
    EXPECT_FALSE(rig.blending());
    EXPECT_EQ(rig.pose().position, rig.flight().pose_at(t).position);
    // A long way (the free camera starts outside the flight's reach) is
    // stretched beyond blend_seconds to the average speed limit.
    ASSERT_GT(distance / CameraRig::kMaxBlendSpeed, rig.blend_seconds);
    EXPECT_GE(frames / 60.0, distance / CameraRig::kMaxBlendSpeed - 1 / 60.0);
    EXPECT_LE(frames / 60.0, M_PI / CameraRig::kMaxBlendTurnRate + 1 / 60.0); // a half turn at most
}

TEST(CameraRig, FreeFlyTakesOverTheViewAndCoastsToAStop) {
    const Room room;
    CameraRig rig(room, CameraMode::Flight);
    double t = 10;
    for (int i = 0; i < 10; ++i) rig.update(InputFrame{}, CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60);
    const CameraPose before = rig.pose();
    rig.update(press(Key::M), CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60); // to follow
    rig.update(press(Key::M), CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60); // to free, mid-blend
    EXPECT_EQ(rig.mode(), CameraMode::Free);
    EXPECT_LT(glm::distance(rig.pose().position, before.position), 0.1f);
    for (int i = 0; i < 300; ++i) rig.update(InputFrame{}, CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60);
    const glm::vec3 stopped = rig.pose().position;
    rig.update(InputFrame{}, CameraWorld{t += 1.0 / 60, nullptr}, 1.0 / 60);
    EXPECT_LT(glm::distance(rig.pose().position, stopped), 1e-4f); // the coast has died away
}

TEST(CameraRig, KeysAndMouseFlyTheFreeCameraOnly) {
    const Room room;
    CameraRig rig(room, CameraMode::Free);
    InputFrame w;
    w.held[int(Key::W)] = true;
    rig.update(InputFrame{}, CameraWorld{}, 1.0 / 60);
    const CameraPose start = rig.pose();
    for (int i = 0; i < 60; ++i) rig.update(w, CameraWorld{}, 1.0 / 60);
    EXPECT_NEAR(glm::distance(rig.pose().position, start.position), rig.free_camera().speed, 1e-3f);
    InputFrame mouse;
    mouse.mouse_dx = 100;
    rig.update(mouse, CameraWorld{}, 1.0 / 60);
    EXPECT_NEAR(rig.pose().yaw - start.yaw, 100 * rig.free_camera().radians_per_pixel, 1e-5f);
    // In flight the keys and the mouse do nothing: the path is fixed.
    CameraRig flight(room, CameraMode::Flight);
    w.mouse_dx = 100;
    flight.update(w, CameraWorld{2.0, nullptr}, 1.0 / 60);
    EXPECT_EQ(flight.pose().position, flight.flight().pose_at(2.0).position);
}

TEST(CameraRig, NPicksTheNextTribbleInFollowMode) {
    const Room room;
    CameraRig rig(room, CameraMode::Follow);
    Crowd crowd(4); // ids 1, 4, 7, 10
    const CameraWorld world{0, &crowd.bodies};
    rig.update(InputFrame{}, world, 1.0 / 60);
    ASSERT_TRUE(rig.follow().has_target);
    const std::uint32_t first = rig.follow().target_id;
    rig.update(press(Key::N), world, 1.0 / 60);
    EXPECT_EQ(rig.follow().target_id, first == 10 ? 1u : first + 3);
}

TEST(CameraRig, FollowSurvivesZeroAndOneTribble) {
    const Room room;
    for (int n : {0, 1}) {
        CameraRig rig(room, CameraMode::Follow);
        Crowd crowd(n);
        for (int i = 0; i < 600; ++i) {
            InputFrame in;
            if (i % 50 == 0) in.pressed.push_back(Key::N);
            crowd.move(i / 60.0);
            rig.update(in, CameraWorld{i / 60.0, &crowd.bodies}, 1.0 / 60);
            const CameraPose p = rig.pose();
            ASSERT_TRUE(std::isfinite(p.position.x + p.position.y + p.position.z + p.yaw + p.pitch)) << n;
            ASSERT_TRUE(room.contains(p.position, -0.29f)) << n;
        }
        EXPECT_EQ(rig.follow().has_target, n == 1);
    }
}

TEST(CameraRig, SameInputsGiveTheSameViewsBitForBit) {
    const Room room;
    auto run = [&](std::vector<CameraPose>* out) {
        CameraRig rig(room, CameraMode::Flight);
        Crowd crowd(6);
        Rng rng(5);
        for (int f = 0; f < 2000; ++f) {
            InputFrame in;
            if (rng.uniform() < 0.01f) in.pressed.push_back(Key::M);
            if (rng.uniform() < 0.01f) in.pressed.push_back(Key::N);
            in.held[int(Key::W)] = rng.uniform() < 0.5f;
            in.mouse_dx = rng.uniform(-20, 20);
            crowd.move(f / 60.0);
            rig.update(in, CameraWorld{f / 60.0, &crowd.bodies}, 1.0 / 60);
            out->push_back(rig.pose());
        }
    };
    std::vector<CameraPose> a, b;
    run(&a);
    run(&b);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].position, b[i].position) << i;
        ASSERT_EQ(a[i].yaw, b[i].yaw) << i;
    }
}

TEST(CameraRig, FiniteAfterHoursOfRandomUse) {
    const Room room;
    CameraRig rig(room, CameraMode::Free);
    Crowd crowd(3);
    Rng rng(9);
    double t = 0;
    for (int f = 0; f < 60 * 60 * 60; ++f) { // an hour at 60 fps
        InputFrame in;
        if (rng.uniform() < 0.001f) in.pressed.push_back(Key::M);
        if (rng.uniform() < 0.001f) in.pressed.push_back(Key::N);
        for (Key k : {Key::W, Key::A, Key::S, Key::D, Key::Q, Key::E, Key::Shift}) in.held[int(k)] = rng.uniform() < 0.2f;
        in.mouse_dx = rng.uniform(-50, 50);
        in.mouse_dy = rng.uniform(-50, 50);
        const double dt = rng.uniform(0.001f, 0.1f);
        t += dt;
        if (f % 60 == 0) crowd.move(t);
        rig.update(in, CameraWorld{t, &crowd.bodies}, dt);
        const CameraPose p = rig.pose();
        ASSERT_TRUE(std::isfinite(p.position.x + p.position.y + p.position.z + p.yaw + p.pitch)) << f;
        ASSERT_LE(std::fabs(p.pitch), kMaxPitch + 1e-6f) << f;
        ASSERT_LE(std::fabs(p.yaw), float(M_PI) + 1e-5f) << f;
    }
    rig.update(InputFrame{}, CameraWorld{NAN, &crowd.bodies}, NAN);
    const CameraPose p = rig.pose();
    EXPECT_TRUE(std::isfinite(p.position.x + p.position.y + p.position.z + p.yaw + p.pitch));
}
