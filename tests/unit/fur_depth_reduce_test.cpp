// The CPU's reduce of a read-back depth (fur/fur_depth_reduce.h): each
// low-resolution texel keeps the nearest depth of the full-resolution pixels
// whose centres lie in it, with its view distance, and touches nothing
// outside its rectangle.
#include <gtest/gtest.h>

#include <vector>

#include "core/rng.h"
#include "fur/fur_depth_reduce.h"

using namespace tribbles;

TEST(FurDepthReduce, NearestOfThePixelCentresInEachTexel) {
    Rng rng(3);
    const float p22 = -1.002f, p32 = -0.2002f; // a perspective projection's
    // Half size and 0.71 of it (a texel holds one or two centres per axis).
    for (const int* s : {(const int[]){40, 30, 20, 15}, (const int[]){40, 30, 28, 21}}) {
        const int w = s[0], h = s[1], lw = s[2], lh = s[3];
        std::vector<std::uint32_t> packed(std::size_t(w) * std::size_t(h));
        for (std::uint32_t& p : packed) p = (std::uint32_t(rng.uniform() * 16777215.0f) << 8) | 0x5Au; // stencil in the low byte
        std::vector<float> rg(std::size_t(lw) * std::size_t(lh) * 2, -7.0f);
        const PixelRect rect{2, 3, lw - 1, lh};
        NearestDepthReduce reduce;
        reduce.run({packed.data(), w, h}, lw, lh, rect, p22, p32, rg.data());
        const float rx = float(w) / float(lw), ry = float(h) / float(lh);
        for (int y = 0; y < lh; ++y)
            for (int x = 0; x < lw; ++x) {
                const float* t = &rg[(std::size_t(y) * std::size_t(lw) + std::size_t(x)) * 2];
                if (x < rect.x0 || x >= rect.x1 || y < rect.y0 || y >= rect.y1) {
                    EXPECT_EQ(t[0], -7.0f) << "texel " << x << "," << y << " outside the rectangle written";
                    continue;
                }
                std::uint32_t nearest = 0xFFFFFFu;
                int centres = 0;
                for (int j = 0; j < h; ++j)
                    for (int i = 0; i < w; ++i) {
                        const float cx = (float(i) + 0.5f) / rx, cy = (float(j) + 0.5f) / ry;
                        if (cx < float(x) || cx >= float(x + 1) || cy < float(y) || cy >= float(y + 1)) continue;
                        ++centres;
                        nearest = std::min(nearest, packed[std::size_t(j) * std::size_t(w) + std::size_t(i)] >> 8);
                    }
                ASSERT_GT(centres, 0);
                const float z = unorm24_depth(nearest << 8);
                EXPECT_EQ(t[0], z) << "texel " << x << "," << y << " (" << lw << " wide)";
                EXPECT_FLOAT_EQ(t[1], p32 / (2.0f * z - 1.0f + p22));
            }
    }
    EXPECT_EQ(unorm24_depth(0xFFFFFF00u), 1.0f);
    EXPECT_EQ(unorm24_depth(0x000000FFu), 0.0f);
}
