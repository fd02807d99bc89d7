// Fur in close-up, rendered in-process: golden images of a tribble at rest,
// moving fast, and at beat 0 and 1, plus checks that what the fur should do
// is visible in the pixels.
#include <gtest/gtest.h>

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
    b.velocity_mean = glm::vec3(6.0f, 0, 0); // moving right: the fur streams left
    const Image img = harness->render(close_up(*harness, b));
    std::string msg;
    EXPECT_TRUE(matches_golden(img, "fur_fast", &msg)) << msg;
}

TEST_F(FurRender, BeatZeroAndOne) {
    FrameView v = close_up(*harness, tribble({0, 0.35f, 0}, 0.35f, kFurColor));
    v.time = 10.3;
    v.beat = 0.0f;
    const Image still = harness->render(v);
    v.beat = 1.0f;
    const Image beat = harness->render(v);
    std::string msg;
    EXPECT_TRUE(matches_golden(still, "fur_beat0", &msg)) << msg;
    EXPECT_TRUE(matches_golden(beat, "fur_beat1", &msg)) << msg;
    // 35.4 dB since fur stopped shadowing itself through the map (a softer
    // coat, so the same motion changes fewer levels); identical would be inf.
    EXPECT_LT(psnr(still, beat), 38.0) << "the beat should visibly move the hair";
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
