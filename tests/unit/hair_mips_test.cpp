// The 8-bit hair texture's mip chain (fur/hair_layout.h): each level's mean
// and spread are those of the full-resolution heights under its texel,
// computed here directly, and the self-shadow's table read from it agrees
// with the one from the 16-bit moments it replaces.
#include <gtest/gtest.h>

#include <cmath>

#include "fur/fur_self_shadow.h"
#include "fur/hair_layout.h"

using namespace tribbles;

namespace {

HairLayout test_layout() {
    HairLayoutDesc d;
    d.size = 64;
    return generate_hair_layout(d);
}

struct Exact {
    double mean = 0, spread = 0, variation = 0, phase = 0;
};

// The heights under texel (x, y) of `layer` at `level`, straight from the layout.
Exact exact_texel(const HairLayout& l, int level, int layer, int x, int y) {
    const int block = 1 << level;
    double s = 0, s2 = 0, b = 0, a = 0;
    for (int j = y * block; j < (y + 1) * block; ++j)
        for (int i = x * block; i < (x + 1) * block; ++i) {
            const std::uint16_t* t = &l.texels[((std::size_t(layer) * l.size + j) * l.size + i) * 4];
            const double h = t[0] / 65535.0;
            s += h, s2 += h * h, b += t[2] / 65535.0, a += t[3] / 65535.0;
        }
    const double n = double(block) * block, mean = s / n;
    return {mean, std::sqrt(std::max(s2 / n - mean * mean, 0.0)), b / n, a / n};
}

} // namespace

TEST(HairMips8, HalveDownToOneTexel) {
    const HairLayout l = test_layout();
    const std::vector<HairMip> mips = hair_layout_mips8(l);
    ASSERT_EQ(mips.size(), 7u); // 64 .. 1
    for (std::size_t k = 0; k < mips.size(); ++k) {
        EXPECT_EQ(mips[k].size, 64 >> k);
        EXPECT_EQ(mips[k].texels.size(), std::size_t(6) * mips[k].size * mips[k].size * 4);
    }
}

TEST(HairMips8, EachTexelHoldsTheMeanAndSpreadOfTheHeightsUnderIt) {
    const HairLayout l = test_layout();
    const std::vector<HairMip> mips = hair_layout_mips8(l);
    const double quantum = 0.5 / 255 + 1e-9;
    int spread_texels = 0;
    for (int level : {0, 1, 3, 6}) {
        const HairMip& m = mips[std::size_t(level)];
        for (int layer = 0; layer < 6; ++layer)
            for (int y = 0; y < m.size; ++y)
                for (int x = 0; x < m.size; ++x) {
                    const Exact e = exact_texel(l, level, layer, x, y);
                    const std::uint8_t* t = &m.texels[((std::size_t(layer) * m.size + y) * m.size + x) * 4];
                    ASSERT_NEAR(t[0] / 255.0, e.mean, quantum) << level << " " << layer << " " << x << " " << y;
                    ASSERT_NEAR(t[1] / 255.0, e.spread, quantum) << level << " " << layer << " " << x << " " << y;
                    ASSERT_NEAR(t[2] / 255.0, e.variation, quantum);
                    ASSERT_NEAR(t[3] / 255.0, e.phase, quantum);
                    spread_texels += t[1] > 10;
                }
    }
    // Level 0 is single hairs (no spread); coarser texels mix hairs and gaps.
    for (std::size_t i = 1; i < mips[0].texels.size(); i += 4) ASSERT_EQ(mips[0].texels[i], 0);
    EXPECT_GT(spread_texels, 1000);
}

TEST(HairMips8, SelfShadowTableAgreesWithTheSixteenBitMoments) {
    const HairLayout l = test_layout();
    CoatMedium eight, sixteen;
    sixteen.hair_bits = 16;
    EXPECT_EQ(eight.hair_bits, 8);
    const auto d8 = coat_optical_depth(l, eight), d16 = coat_optical_depth(l, sixteen);
    for (int i = 0; i < kOpticalDepthSamples; ++i) EXPECT_NEAR(d8[std::size_t(i)], d16[std::size_t(i)], 0.01f * d16[0]) << i;
}
