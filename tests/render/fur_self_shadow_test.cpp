// The analytic fur self-shadow (fur.self_shadow=1, what low, medium and
// high draw) against the march through the hairs (fur.self_shadow=32, the
// reference's): the same scenes, everything else equal, must agree on the
// tribble's pixels, in close-up and far away, with the sun low and high.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "bench/region_error.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

const glm::vec3 kFurColor(0.32f, 0.15f, 0.06f);
constexpr int kWidth = 240, kHeight = 180;

struct Scene {
    const char* name;
    float sun_degrees;  // the sun's height above the floor
    float distance;     // eye to the tribble, metres (radius 0.35)
    float beat = 0;     // the music's beat energy: hairs stretch and shrink
    double time = 0;    // with the beat: the coat's mean phase shrinks it at 0.083 s, stretches it at 0.248 s
    double min_ssim = 0.99;
};

// A low sun beside the eye, a low sun from the side (the coat's lit half
// against its shaded half), a high sun; near (crisp hairs) and far
// (mipmapped texels: the coat's density, not its hairs).
const Scene kScenes[] = {
    {"low sun, close-up", 22, 1.0f},  {"low sun from the side, close-up", 22, 1.2f},
    {"high sun, close-up", 65, 1.0f}, {"low sun, far", 22, 6.0f},
    {"high sun, far", 65, 6.0f},
    {"on a beat, shrunk, far", 40, 6.0f, 1.0f, 0.0827},
    {"on a beat, stretched, far", 40, 6.0f, 1.0f, 0.2480},
    // Nearer, each texel's hairs stretch in their own phase, its neighbours
    // in theirs: the brightness agrees, the texture a little less.
    {"on a beat, close-up", 40, 1.0f, 1.0f, 0.0827, 0.975},
};

FrameView scene_view(RenderHarness& h, const Scene& s, int index) {
    const glm::vec3 at(0, 0.35f, 0);
    const float e = glm::radians(s.sun_degrees);
    const float side = index == 1 ? 1.6f : 0.4f; // azimuth from the view direction, radians
    const glm::vec3 light(std::sin(side) * std::cos(e), std::sin(e), std::cos(side) * std::cos(e));
    FrameView v = h.view(at + glm::vec3(0.0f, 0.25f, 1.0f) * s.distance, at, light);
    v.bodies.push_back(tribble(at, 0.35f, kFurColor));
    v.beat = s.beat;
    v.time = s.time;
    return v;
}

struct Shot {
    Image image;
    PixelMask fur;
};

// Every scene drawn at `high` with this self-shadow setting.
std::vector<Shot> draw_scenes(const char* self_shadow) {
    RenderHarness h(kWidth, kHeight, {self_shadow, "fur.march=0"}); // the shells' self-shadow
    EXPECT_TRUE(h.ok()) << h.error();
    std::vector<Shot> out;
    if (!h.ok()) return out;
    int i = 0;
    for (const Scene& s : kScenes) {
        Shot shot;
        shot.image = h.render(scene_view(h, s, i++));
        shot.fur = dilate(PixelMask{kWidth, kHeight, h.coverage()}, 2);
        out.push_back(std::move(shot));
    }
    return out;
}

// Mean luminance over a region.
double mean_luminance(const Image& img, const PixelMask& region) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            if (!region.on[std::size_t(y * img.width + x)]) continue;
            const std::uint8_t* p = img.pixel(x, y);
            sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            ++n;
        }
    return n ? sum / n : 0;
}

} // namespace

TEST(FurSelfShadow, AnalyticAgreesWithTheMarchedReference) {
    const std::vector<Shot> marched = draw_scenes("fur.self_shadow=32");
    const std::vector<Shot> analytic = draw_scenes("fur.self_shadow=1");
    const std::vector<Shot> off = draw_scenes("fur.self_shadow=0");
    ASSERT_EQ(marched.size(), std::size(kScenes));
    ASSERT_EQ(analytic.size(), marched.size());
    const PixelMask none{kWidth, kHeight, std::vector<std::uint8_t>(std::size_t(kWidth * kHeight), 0)};
    for (std::size_t i = 0; i < marched.size(); ++i) {
        const PixelMask& fur = marched[i].fur;
        const FrameError a = frame_error(marched[i].image, analytic[i].image, fur, none);
        const FrameError o = frame_error(marched[i].image, off[i].image, fur, none);
        const double lm = mean_luminance(marched[i].image, fur), la = mean_luminance(analytic[i].image, fur);
        std::printf("%-34s fur px %5d  SSIM analytic %.4f off %.4f  luminance marched %.1f analytic %.1f\n",
                    kScenes[i].name, a.fur.pixels, a.fur.ssim, o.fur.ssim, lm, la);
        EXPECT_GT(a.fur.pixels, 300) << kScenes[i].name;
        // The term matters here: without it the coat is visibly off.
        EXPECT_LT(o.fur.ssim, a.fur.ssim - 0.01) << kScenes[i].name;
        // The crisp layout's table (before the coat was averaged as the march
        // samples it) scored 0.983-0.996 and was 1.5-2% darker; without the
        // beat's stretch the coat was 3.5% darker on a beat.
        EXPECT_GE(a.fur.ssim, kScenes[i].min_ssim) << kScenes[i].name;
        EXPECT_NEAR(la, lm, 0.01 * lm) << kScenes[i].name;
    }
}
