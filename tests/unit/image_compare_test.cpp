#include <gtest/gtest.h>

#include <cmath>

#include "core/image_compare.h"
#include "test_images.h"

using namespace tribbles;

TEST(ImageCompare, IdenticalImagesHaveInfinitePsnr) {
    const Image a = test::flat_image(8, 8, 100);
    const ImageDifference d = compare_images(a, a, 8);
    EXPECT_TRUE(std::isinf(d.psnr_db));
    EXPECT_EQ(d.fraction_off, 0.0);
    EXPECT_EQ(d.max_channel_error, 0.0);
}

TEST(ImageCompare, UniformOffsetGivesKnownPsnr) {
    // Every channel off by 10: MSE = 100, PSNR = 10 log10(255^2 / 100) = 28.13 dB.
    const ImageDifference d = compare_images(test::flat_image(8, 8, 100), test::flat_image(8, 8, 110), 8);
    EXPECT_NEAR(d.psnr_db, 28.1308, 1e-3);
    EXPECT_EQ(d.fraction_off, 1.0);
    EXPECT_EQ(d.max_channel_error, 10.0);
}

TEST(ImageCompare, CountsPixelsBeyondThreshold) {
    Image a = test::flat_image(10, 10, 50), b = a;
    b.pixel(3, 4)[1] = 200;  // one pixel far off
    b.pixel(5, 5)[0] = 55;   // one pixel within threshold
    const ImageDifference d = compare_images(a, b, 8);
    EXPECT_DOUBLE_EQ(d.fraction_off, 0.01);
    EXPECT_EQ(d.max_channel_error, 150.0);
    EXPECT_GT(d.diff.pixel(3, 4)[1], d.diff.pixel(0, 0)[1]);
}

TEST(Image, FlipRowsSwapsTopAndBottom) {
    Image img(2, 3);
    img.pixel(0, 0)[0] = 1;
    img.pixel(1, 2)[0] = 9;
    flip_rows(img);
    EXPECT_EQ(img.pixel(0, 2)[0], 1);
    EXPECT_EQ(img.pixel(1, 0)[0], 9);
}

TEST(Image, UniformDetectsBlankFrames) {
    Image img = test::flat_image(4, 4, 7);
    EXPECT_TRUE(is_uniform(img));
    img.pixel(2, 2)[2] = 8;
    EXPECT_FALSE(is_uniform(img));
}
