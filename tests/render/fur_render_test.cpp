// Fur in close-up, rendered in-process: golden images of a tribble at rest,
// moving fast, and at beat 0 and 1, plus checks that what the fur should do
// is visible in the pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/image_compare.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

const glm::vec3 kFurColor(0.32f, 0.15f, 0.06f);
const glm::vec3 kLight(0.5f, 0.8f, 0.35f);

FrameView close_up(RenderHarness& h, const BodyInstance& b) {
    FrameView v = h.view(b.position + glm::vec3(0.0f, 0.3f, 0.95f), b.position, kLight);
    v.bodies.push_back(b);
    return v;
}

double psnr(const Image& a, const Image& b) { return compare_images(a, b, 8).psnr_db; }

// Where the tribble's pixels (core and fur, from the renderer's coverage
// marks) lie across the frame: their mean column and their extent.
struct Extent {
    double mean_x = 0;
    int left = 1 << 30, right = -1, pixels = 0;
};
Extent coverage_extent(const RenderHarness& h, int width) {
    Extent e;
    const std::vector<std::uint8_t>& c = h.coverage();
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (!c[i]) continue;
        const int x = int(i % std::size_t(width));
        e.mean_x += x;
        e.left = std::min(e.left, x);
        e.right = std::max(e.right, x);
        ++e.pixels;
    }
    if (e.pixels) e.mean_x /= e.pixels;
    return e;
}

} // namespace

// Fine detail: mean absolute difference between each pixel's luminance and
// its 3x3 neighbourhood's mean, over the central third of the image.
double high_frequency(const Image& img) {
    auto lum = [&](int x, int y) {
        const std::uint8_t* p = img.pixel(x, y);
        return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    };
    double sum = 0;
    int n = 0;
    for (int y = img.height / 3; y < 2 * img.height / 3; ++y)
        for (int x = img.width / 3; x < 2 * img.width / 3; ++x) {
            double mean = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) mean += lum(x + dx, y + dy) / 9.0;
            sum += std::fabs(lum(x, y) - mean);
            ++n;
        }
    return sum / n;
}

// One harness (one OSMesa context) per test: only one is ever current.
class FurRender : public ::testing::Test {
protected:
    void SetUp() override {
        harness = std::make_unique<RenderHarness>(320, 240, std::initializer_list<const char*>{"fur.lod=0"});
        ASSERT_TRUE(harness->ok()) << harness->error();
    }
    std::unique_ptr<RenderHarness> harness;
};

TEST_F(FurRender, AtRest) {
    const Image img = harness->render(close_up(*harness, tribble({0, 0.35f, 0}, 0.35f, kFurColor)));
    std::string msg;
    EXPECT_TRUE(matches_golden(img, "fur_rest", &msg)) << msg;
}

TEST_F(FurRender, MovingFastBendsBackwards) {
    BodyInstance b = tribble({0, 0.35f, 0}, 0.35f, kFurColor);
    harness->render(close_up(*harness, b));
    const Extent rest = coverage_extent(*harness, 320);
    b.velocity_mean = glm::vec3(6.0f, 0, 0); // moving right: the fur streams left
    const Image img = harness->render(close_up(*harness, b));
    const Extent right = coverage_extent(*harness, 320);
    std::string msg;
    EXPECT_TRUE(matches_golden(img, "fur_fast", &msg)) << msg;
    b.velocity_mean = glm::vec3(-6.0f, 0, 0);
    harness->render(close_up(*harness, b));
    const Extent left = coverage_extent(*harness, 320);
    std::printf("coverage mean column: rest %.1f, moving right %.1f, moving left %.1f; left edge %d / %d / %d\n",
                rest.mean_x, right.mean_x, left.mean_x, rest.left, right.left, left.left);
    ASSERT_GT(rest.pixels, 5000) << "the close-up shows the tribble";
    // The drawn fur (the shader's bend, not its C++ mirror) trails the motion:
    // it leans left when the tribble moves right, and right when it moves left.
    EXPECT_LT(right.mean_x, rest.mean_x - 2.0);
    EXPECT_LT(right.left, rest.left - 3);
    EXPECT_GT(left.mean_x, rest.mean_x + 2.0);
    EXPECT_GT(left.right, rest.right + 3);
}

TEST_F(FurRender, BeatZeroHalfAndOne) {
    FrameView v = close_up(*harness, tribble({0, 0.35f, 0}, 0.35f, kFurColor));
    v.time = 10.3;
    v.beat = 0.0f;
    const Image still = harness->render(v);
    v.beat = 0.5f;
    const Image half = harness->render(v);
    v.beat = 1.0f;
    const Image beat = harness->render(v);
    std::string msg;
    // Beat 0 is the fur at rest, whatever the time (its own golden would be
    // fur_rest's bytes again).
    EXPECT_TRUE(matches_golden(still, "fur_rest", &msg)) << msg;
    EXPECT_TRUE(matches_golden(half, "fur_beat_half", &msg)) << msg;
    EXPECT_TRUE(matches_golden(beat, "fur_beat1", &msg)) << msg;
    // 35.4 dB since fur stopped shadowing itself through the map (a softer
    // coat, so the same motion changes fewer levels); identical would be inf.
    EXPECT_LT(psnr(still, beat), 38.0) << "the beat should visibly move the hair";
    // A stronger beat moves the hair further from rest.
    EXPECT_GT(psnr(still, half), psnr(still, beat));
}

TEST(OverlayRender, StatusAndHelpAtAFixedFrameTime) {
    // The overlay's own golden: headless runs measure real frame times, so
    // this frame's are set by hand.
    RenderHarness h(640, 360, {}, true);
    ASSERT_TRUE(h.ok()) << h.error();
    FrameView v = close_up(h, tribble({0, 0.35f, 0}, 0.35f, kFurColor));
    static const HelpLine help[] = {{"Esc", "quit"}, {"W A S D", "move"}, {"M", "camera mode"}, {"H", "this help"}};
    v.overlay.visible = true;
    v.overlay.help = true;
    v.overlay.frame_ms = 16.7f;
    v.overlay.fps = 60;
    v.overlay.camera_mode = "follow";
    v.overlay.follow_target = 3;
    v.overlay.tribbles = 24;
    v.overlay.help_lines = help;
    v.overlay.help_count = 4;
    v.beat = 0.6f;
    const Image img = h.render(v);
    std::string msg;
    EXPECT_TRUE(matches_golden(img, "overlay_help", &msg)) << msg;
}

TEST(FurShells, ThirtyTwoShellsShowHairThatOneShellCannot) {
    const BodyInstance b = tribble({0, 0.35f, 0}, 0.35f, kFurColor);
    auto render = [&](std::initializer_list<const char*> settings) {
        RenderHarness h(320, 240, settings);
        EXPECT_TRUE(h.ok()) << h.error();
        return h.ok() ? h.render(close_up(h, b)) : Image(320, 240);
    };
    const Image bare = render({"fur.enabled=0"});
    const Image one = render({"fur.lod=0", "fur.shells=1"});
    const Image many = render({"fur.lod=0", "fur.shells=32"});
    const double difference = psnr(one, many);
    std::printf("1 vs 32 shells: PSNR %.1f dB; fine detail (mean |lum - 3x3 mean|): 32 shells %.2f, 1 shell %.2f, "
                "bare core %.2f\n", difference, high_frequency(many), high_frequency(one), high_frequency(bare));
    EXPECT_LT(difference, 25.0) << "32 shells should look clearly different from 1";
    EXPECT_GT(high_frequency(many), 5 * high_frequency(bare)) << "32 shells should show individual hairs";
}
