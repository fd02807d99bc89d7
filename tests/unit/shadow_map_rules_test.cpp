// The shadow map's two rules that save work: its size follows the view
// (light/shadow_map_size.h) and the walls' depth is kept while everything
// it depends on is bit-identical (light/static_depth_key.h).
#include <gtest/gtest.h>

#include <cmath>

#include "light/shadow_map_size.h"
#include "light/static_depth_key.h"

using namespace tribbles;

TEST(ShadowMapSize, ATinyViewGetsASmallMap) {
    EXPECT_EQ(shadow_map_size(2048, 5, 16, 16), 128);  // 80 texels needed: the smallest map
    EXPECT_EQ(shadow_map_size(2048, 5, 160, 90), 1024); // 800 needed
    EXPECT_EQ(shadow_map_size(2048, 5, 16, 160), 1024); // the longer side counts
}

TEST(ShadowMapSize, PresetSizesAreKeptFromTheGoldensUp) {
    for (int width : {256, 320, 640, 1280, 1920})
        EXPECT_EQ(shadow_map_size(2048, 5, width, width * 9 / 16), 2048) << width;
    EXPECT_EQ(shadow_map_size(1024, 5, 320, 180), 1024); // low
}

TEST(ShadowMapSize, ZeroMeansAlwaysTheMaximum) {
    EXPECT_EQ(shadow_map_size(4096, 0, 16, 16), 4096);
    EXPECT_EQ(shadow_map_size(4096, -1, 16, 16), 4096);
    EXPECT_EQ(shadow_map_size(4096, NAN, 16, 16), 4096);
}

TEST(ShadowMapSize, APowerOfTwoWithAtLeastTheTexelsAskedNeverAboveTheMaximum) {
    for (int max_size : {512, 2048, 4096})
        for (float k : {0.5f, 1.0f, 1.6f, 3.2f, 5.0f})
            for (int w = 1; w <= 2000; w += 37) {
                const int size = shadow_map_size(max_size, k, w, 2 * w / 3);
                EXPECT_LE(size, max_size);
                EXPECT_EQ(size & (size - 1), 0) << size;
                EXPECT_TRUE(size == max_size || size == kMinShadowMapSize || size >= k * w) << w << " " << k;
                EXPECT_TRUE(size == kMinShadowMapSize || size / 2 < k * w) << "no larger than needed: " << w;
            }
}

TEST(StaticDepthKey, KeptOnlyWhileLightFrustumBiasAndSizeAreBitIdentical) {
    StaticDepthKey a;
    a.light_view_projection[3][1] = 0.25f;
    a.slope_bias = 2;
    a.constant_bias = 4;
    a.map_size = 2048;
    EXPECT_TRUE(same_static_depth(a, a));
    StaticDepthKey b = a;
    b.light_view_projection[1][2] = std::nextafter(b.light_view_projection[1][2], 1.0f); // the light turned a hair
    EXPECT_FALSE(same_static_depth(a, b));
    b = a;
    b.light_view_projection[3][0] += 1e-3f; // the window moved
    EXPECT_FALSE(same_static_depth(a, b));
    b = a;
    b.slope_bias = 2.5f;
    EXPECT_FALSE(same_static_depth(a, b));
    b = a;
    b.constant_bias = 5;
    EXPECT_FALSE(same_static_depth(a, b));
    b = a;
    b.map_size = 1024;
    EXPECT_FALSE(same_static_depth(a, b));
}
