// Coat and hair colours (fur/coat_color.h) and the coat's self-shadow depth
// (fur/fur_self_shadow.h): a hair keeps one hue on every shell, hairs differ
// in hue, both seeded; tribbles wear seeded natural coats and the pale one
// stays pale; the optical depth falls from root to tip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fur/coat_color.h"
#include "fur/fur_self_shadow.h"
#include "fur/hair_layout.h"

using namespace tribbles;

namespace {

const glm::vec3 kBrown(0.5f, 0.3f, 0.15f);
const glm::vec3 kPale(0.93f, 0.9f, 0.84f);
const float kTenDegrees = 0.17453293f;

// HSV hue in degrees.
float hue_of(const glm::vec3& c) {
    const float hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b}), d = hi - lo;
    if (d <= 0) return 0;
    const float h = hi == c.r ? (c.g - c.b) / d : hi == c.g ? 2 + (c.b - c.r) / d : 4 + (c.r - c.g) / d;
    return std::fmod(h * 60 + 360, 360);
}

HairLayout small_layout(std::uint64_t seed) {
    HairLayoutDesc d;
    d.size = 48;
    d.seed = seed;
    return generate_hair_layout(d);
}

// The albedo of texel t (hair layout channels b and a) at height h.
glm::vec3 texel_albedo(const HairLayout& l, std::size_t t, float h, float hue) {
    return hair_albedo(kBrown, l.texels[t * 4 + 2] / 65535.0f, l.texels[t * 4 + 3] / 65535.0f, h, hue);
}

// Standard deviation of the hue over every texel inside a hair.
float hue_spread(const HairLayout& l, float hue) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (std::size_t t = 0; t < l.texels.size() / 4; ++t) {
        if (l.texels[t * 4] == 0) continue;
        const double h = hue_of(texel_albedo(l, t, 0.5f, hue));
        sum += h, sum2 += h * h, ++n;
    }
    const double mean = sum / n;
    return float(std::sqrt(std::max(0.0, sum2 / n - mean * mean)));
}

} // namespace

TEST(HairColor, AHairKeepsItsHueOnEveryShell) {
    const HairLayout l = small_layout(0x7121bb1e5);
    int hairs = 0;
    for (std::size_t t = 0; t < l.texels.size() / 4; ++t) {
        if (l.texels[t * 4] == 0) continue;
        ++hairs;
        const glm::vec3 root = texel_albedo(l, t, 0.05f, kTenDegrees);
        for (float h : {0.3f, 0.6f, 0.95f}) {
            const glm::vec3 c = texel_albedo(l, t, h, kTenDegrees);
            ASSERT_NEAR(hue_of(c), hue_of(root), 0.01f) << "texel " << t << " height " << h;
            ASSERT_GE(c.r, root.r); // only brighter toward the tip
        }
    }
    EXPECT_GT(hairs, 1000);
}

TEST(HairColor, HairsDifferInHueNotOnlyInBrightness) {
    const HairLayout l = small_layout(0x7121bb1e5);
    EXPECT_LT(hue_spread(l, 0), 0.01f);         // hue off: brightness only
    EXPECT_GT(hue_spread(l, kTenDegrees), 2.0f); // measured 3.3 degrees at 10
}

TEST(HairColor, IsSeeded) {
    const HairLayout a = small_layout(1), b = small_layout(1), c = small_layout(2);
    int same = 0, differ = 0;
    for (std::size_t t = 0; t < a.texels.size() / 4; ++t) {
        same += texel_albedo(a, t, 0.5f, kTenDegrees) == texel_albedo(b, t, 0.5f, kTenDegrees);
        differ += texel_albedo(a, t, 0.5f, kTenDegrees) != texel_albedo(c, t, 0.5f, kTenDegrees);
    }
    EXPECT_EQ(same, int(a.texels.size() / 4));
    EXPECT_GT(differ, int(a.texels.size() / 8));
}

TEST(CoatPalette, SeededPerTribbleAndEveryCoatWorn) {
    std::set<int> worn;
    for (std::uint32_t id = 0; id < 200; ++id) {
        EXPECT_EQ(coat_palette_index(id), coat_palette_index(id));
        EXPECT_EQ(coat_color(id, kBrown), coat_color(id, kBrown));
        worn.insert(coat_palette_index(id));
    }
    EXPECT_EQ(worn.size(), coat_palettes().size());
    int differ = 0;
    for (std::uint32_t id = 1; id < 50; ++id) differ += coat_color(id, kBrown) != coat_color(0, kBrown);
    EXPECT_GT(differ, 25);
}

TEST(CoatPalette, NaturalBrownsAndThePaleOneStaysPale) {
    // Every coat of the spawn range's ends stays a warm brown to orange and
    // never passes for the pale special tribble, which keeps its colour.
    for (const glm::vec3 spawn : {glm::vec3(0.35f, 0.17f, 0.07f), glm::vec3(0.85f, 0.62f, 0.38f)})
        for (std::uint32_t id = 0; id < 60; ++id) {
            const glm::vec3 c = coat_color(id, spawn);
            EXPECT_GE(hue_of(c), 10.0f) << id;
            EXPECT_LE(hue_of(c), 50.0f) << id;
            EXPECT_FALSE(is_pale_coat(c)) << id;
        }
    for (std::uint32_t id = 0; id < 60; ++id) EXPECT_EQ(coat_color(id, kPale), kPale);
    EXPECT_TRUE(is_pale_coat(kPale));
}

TEST(CoatOpticalDepth, FallsFromRootToNothingAtTheTips) {
    const HairLayout l = small_layout(0x7121bb1e5);
    const auto d = coat_optical_depth(l, CoatMedium{});
    EXPECT_GT(d.front(), 1.0f);
    EXPECT_NEAR(d.back(), 0.0f, 1e-6f);
    for (int i = 1; i < kOpticalDepthSamples; ++i) EXPECT_LT(d[std::size_t(i)], d[std::size_t(i) - 1]) << i;
    // Denser fur lies deeper.
    HairLayoutDesc dense;
    dense.size = 48;
    dense.hairs_per_steradian *= 2;
    EXPECT_GT(coat_optical_depth(generate_hair_layout(dense), CoatMedium{})[2], d[2]);
}

TEST(CoatOpticalDepth, AveragedOverTheFilteredTexelsTheMarchReads) {
    // The march reads mipmapped texels: a share of hairs, not crisp hairs,
    // so the coat is lighter near the roots than the crisp layout's mean
    // (-ln(1 - mean) < mean of -ln), and from level 3 on the table settles.
    const HairLayout l = generate_hair_layout(HairLayoutDesc{});
    CoatMedium crisp, filtered, coarsest;
    crisp.mip_level = 0;
    coarsest.mip_level = 6;
    const auto d0 = coat_optical_depth(l, crisp), d3 = coat_optical_depth(l, filtered), d6 = coat_optical_depth(l, coarsest);
    EXPECT_EQ(filtered.mip_level, 3);
    EXPECT_LT(d3[0], 0.8f * d0[0]);
    for (int i = 0; i < kOpticalDepthSamples; ++i) EXPECT_NEAR(d3[std::size_t(i)], d6[std::size_t(i)], 0.02f * d6[0]) << i;
}
