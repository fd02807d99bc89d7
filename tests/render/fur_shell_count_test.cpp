// The reference's fur must not depend on how its shells are stored: drawn
// the way the reference composes a frame, fewer shells converge on 128 as
// their count grows. In an 8-bit target they did not (16, 32, 64 shells all
// stayed as far from 128 as each other): every blend rounds to 1/255, so
// 128 faint shells lost light that fewer, stronger shells kept, in bands
// no other count reproduced (render/float_target.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "bench/region_error.h"
#include "render_harness.h"

using namespace tribbles;
using namespace tribbles::test;

namespace {

// A pale tribble close to the camera, lit from the side: the flight's worst
// frame, where the 8-bit bands showed most.
const glm::vec3 kPaleFur(0.72f, 0.70f, 0.66f);
const glm::vec3 kLight(0.6f, 0.55f, 0.3f);
constexpr int kWidth = 320, kHeight = 240;

struct Shot {
    Image image;
    PixelMask fur;
};

Shot render_shells(int shells) {
    const std::string count = "fur.shells=" + std::to_string(shells);
    RenderHarness h(kWidth, kHeight, {"render.float_color=1", "fur.lod=0", count.c_str()});
    EXPECT_TRUE(h.ok()) << h.error();
    if (!h.ok()) return {Image(kWidth, kHeight), {kWidth, kHeight, {}}};
    const BodyInstance b = tribble({0, 0.35f, 0}, 0.35f, kPaleFur);
    FrameView v = h.view(b.position + glm::vec3(0.25f, 0.2f, 1.0f), b.position, kLight);
    v.bodies.push_back(b);
    Shot s;
    s.image = h.render(v);
    s.fur = dilate({kWidth, kHeight, h.coverage()}, 2);
    return s;
}

} // namespace

TEST(FurShellCount, TheReferenceComposesInFloat) {
    Settings s;
    s.apply_quality(Quality::Reference);
    EXPECT_TRUE(s.values().render.float_color) << "128 shells in 8 bits round their light away";
}

TEST(FurShellCount, FewerShellsConvergeOnTheReferenceCount) {
    const Shot reference = render_shells(128);
    ASSERT_GT(reference.fur.count(), 20000) << "the close-up shows the tribble";
    double dissimilarity[3];
    const int counts[3] = {16, 32, 64};
    for (int i = 0; i < 3; ++i) {
        const Image img = render_shells(counts[i]).image;
        const RegionError e = region_error(reference.image, img, ssim_map(reference.image, img), reference.fur);
        dissimilarity[i] = 1 - e.ssim;
        std::printf("%d shells against 128: fur-region SSIM %.4f, PSNR %.1f dB\n", counts[i], e.ssim, e.psnr);
    }
    // Each doubling of the count takes a clear step toward 128 shells, and
    // 64 are close (8 bits: 0.93, 0.92 for 32, 64).
    EXPECT_LT(dissimilarity[1], 0.8 * dissimilarity[0]);
    EXPECT_LT(dissimilarity[2], 0.01);
    EXPECT_LT(dissimilarity[2], 0.7 * dissimilarity[1]);
}
