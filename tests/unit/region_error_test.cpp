// The benchmark's region error: dilation by a disc, the shadow region from
// a shadow-term image, SSIM and PSNR restricted to a region (a change outside
// it leaves its PSNR alone, one inside it lowers both), the reference
// against itself exact, and frames without the region left out of its figures.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/region_error.h"
#include "test_images.h"

using namespace tribbles;

namespace {

PixelMask empty_mask(int w, int h) { return {w, h, std::vector<std::uint8_t>(std::size_t(w) * h, 0)}; }

PixelMask box(int w, int h, int x0, int y0, int x1, int y1) {
    PixelMask m = empty_mask(w, h);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) m.on[std::size_t(y) * w + x] = 1;
    return m;
}

void paint(Image& img, int x0, int y0, int x1, int y1, std::uint8_t v) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = v;
}

} // namespace

TEST(RegionError, DilateGrowsAPixelIntoADiscOfRadiusTwo) {
    PixelMask m = empty_mask(20, 20);
    m.on[10 * 20 + 10] = 1;
    const PixelMask d = dilate(m, 2);
    EXPECT_EQ(d.count(), 13); // the lattice points with x^2 + y^2 <= 4
    EXPECT_TRUE(d.on[10 * 20 + 12]);
    EXPECT_TRUE(d.on[11 * 20 + 11]);
    EXPECT_FALSE(d.on[12 * 20 + 12]); // (2, 2) is farther than 2
    EXPECT_FALSE(d.on[10 * 20 + 13]);
    // At a corner the disc is clipped, never wrapped.
    PixelMask c = empty_mask(20, 20);
    c.on[0] = 1;
    EXPECT_EQ(dilate(c, 2).count(), 6);
    EXPECT_EQ(dilate(c, 0).count(), 1);
}

TEST(RegionError, ShadowRegionIsWhereTheTermIsBelowTheThreshold) {
    Image term(4, 1);
    const std::uint8_t values[4] = {255, 250, 249, 0};
    for (int x = 0; x < 4; ++x) term.pixel(x, 0)[0] = values[x];
    const PixelMask s = shadow_region(term, 250);
    EXPECT_EQ(s.count(), 2);
    EXPECT_FALSE(s.on[0]);
    EXPECT_FALSE(s.on[1]);
    EXPECT_TRUE(s.on[2]);
    EXPECT_TRUE(s.on[3]);
}

TEST(RegionError, IdenticalImagesAreExact) {
    const Image a = test::noise_image(64, 48, 3);
    const PixelMask region = box(64, 48, 10, 10, 30, 30);
    const FrameError e = frame_error(a, a, region, empty_mask(64, 48));
    EXPECT_EQ(e.ssim, 1.0);
    EXPECT_EQ(e.psnr, kPsnrCap);
    EXPECT_EQ(e.fur.ssim, 1.0);
    EXPECT_EQ(e.fur.psnr, kPsnrCap);
    EXPECT_EQ(e.fur.pixels, 400);
    EXPECT_EQ(e.shadow.pixels, 0);
}

TEST(RegionError, AChangeOutsideTheRegionLeavesItsPsnrAlone) {
    const Image a = test::noise_image(96, 64, 5);
    Image b = a;
    paint(b, 70, 40, 90, 60, 0); // far from the region (more than a window away)
    const PixelMask region = box(96, 64, 5, 5, 30, 30);
    const SsimMap map = ssim_map(a, b);
    const RegionError inside = region_error(a, b, map, region);
    EXPECT_TRUE(std::isinf(inside.psnr));
    EXPECT_DOUBLE_EQ(inside.ssim, 1.0);
    EXPECT_LT(map.mean(), 1.0); // the whole frame does see it
    const RegionError there = region_error(a, b, map, box(96, 64, 70, 40, 90, 60));
    EXPECT_LT(there.ssim, 0.5);
    EXPECT_LT(there.psnr, 20.0);
}

TEST(RegionError, RegionSsimIsTheMapAveragedOverItsPixels) {
    const Image a = test::noise_image(40, 30, 7), b = test::noise_image(40, 30, 8);
    const SsimMap map = ssim_map(a, b);
    EXPECT_DOUBLE_EQ(map.mean(), ssim(a, b));
    PixelMask all = empty_mask(40, 30);
    std::fill(all.on.begin(), all.on.end(), 1);
    double sum = 0;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) sum += map.at_pixel(x, y);
    EXPECT_NEAR(region_error(a, b, map, all).ssim, sum / 1200, 1e-12);
    // Pixels nearer the border than half a window take the nearest window.
    EXPECT_EQ(map.at_pixel(0, 0), map.windows[0]);
    EXPECT_EQ(map.at_pixel(39, 29), map.windows.back());
}

TEST(RegionError, FramesWithoutTheRegionAreLeftOut) {
    ErrorSeries s;
    FrameError seen;
    seen.ssim = 0.9;
    seen.psnr = 30;
    seen.fur = {100, 0.8, 25};
    seen.shadow = {50, 0.7, 20};
    FrameError unseen;
    unseen.ssim = 0.95;
    unseen.psnr = 40;
    s.add(seen);
    s.add(unseen);
    const ErrorSummary r = summarize_errors(s);
    EXPECT_DOUBLE_EQ(r.ssim_min, 0.9);
    EXPECT_DOUBLE_EQ(r.ssim_mean, 0.925);
    EXPECT_DOUBLE_EQ(r.fur_ssim_min, 0.8);
    EXPECT_DOUBLE_EQ(r.fur_ssim_mean, 0.8);
    EXPECT_DOUBLE_EQ(r.fur_psnr_mean, 25);
    EXPECT_DOUBLE_EQ(r.fur_pixels, 50); // a mean over all frames
    EXPECT_DOUBLE_EQ(r.shadow_ssim_mean, 0.7);
}
