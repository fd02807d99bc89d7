// The room's lit floor and walls are never shaded pure black: sky light
// reaches every face, so a black pixel is a NaN or infinity out of the
// shading. Seen on the probe's 12-second flight frame at render.scale 0.6
// (768 x 432, drawn here at that size): one grout pixel where the filtered
// relief normal came out longer than 1, which put Toksvig's highlight
// exponent past its pole (shaders/room.frag).
#include <gtest/gtest.h>

#include <cmath>

#include "core/input.h"
#include "demo/demo_world.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

// Pixels outside the tribbles (coverage 0) with r = g = b = 0.
int black_room_pixels(const Image& image, const std::vector<std::uint8_t>& coverage) {
    int black = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (!coverage[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] && !p[0] && !p[1] && !p[2])
                ++black;
        }
    return black;
}

} // namespace

TEST(RoomShading, NoBlackPixelOnTheProbesTwelveSecondFrame) {
    constexpr int kWidth = 768, kHeight = 432; // 1280 x 720 at render.scale 0.6
    RenderHarness h(kWidth, kHeight);
    ASSERT_TRUE(h.ok()) << h.error();
    DemoWorldDesc wd;
    wd.camera = CameraMode::Flight;
    DemoWorld world(wd);
    Tunables setup = Settings().values();
    setup.physics.max_steps = 100; // as tools/render_probe steps its frames
    std::string error;
    ASSERT_TRUE(world.init(setup, &error)) << error;
    FrameView view;
    const InputFrame no_input;
    world.update(0.0, no_input, kWidth, kHeight, &view);
    world.update(12.0, no_input, kWidth, kHeight, &view); // the probe's frame 1 of 3
    const Image image = h.render(view);
    EXPECT_EQ(black_room_pixels(image, h.coverage()), 0);
}

// The same over floor and walls from 60 places, heights and distances, no
// tribbles: before the clamp 36 pixels of these came out black.
TEST(RoomShading, NoBlackPixelAnywhereInTheRoom) {
    RenderHarness h(640, 360);
    ASSERT_TRUE(h.ok()) << h.error();
    const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 0.8f, 0.3f));
    int black = 0, views = 0;
    for (int i = 0; i < 60; ++i) {
        const float a = 0.7f * float(i), height = 0.4f + 0.25f * float(i % 8);
        const glm::vec3 eye(3.5f * std::cos(a), height, 3.5f * std::sin(a));
        const glm::vec3 target(-1.7f * std::cos(a + 0.9f), 0.1f * float(i % 5), -1.7f * std::sin(a + 0.9f));
        const Image image = h.render(h.view(eye, target, light));
        black += black_room_pixels(image, h.coverage());
        ++views;
    }
    EXPECT_EQ(black, 0) << "in " << views << " views";
}
