// SSIM against values known independently: closed forms for flat images and a
// direct (non-separable, per-window) evaluation of the paper's formula.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "core/ssim.h"
#include "test_images.h"

using namespace tribbles;

namespace {

// Wang et al.'s formula evaluated window by window, straight from the definition.
double reference_ssim(const Image& a, const Image& b) {
    const int n = 11;
    double wsum = 0, g[n];
    for (int i = 0; i < n; ++i) wsum += g[i] = std::exp(-(i - 5.0) * (i - 5.0) / (2 * 1.5 * 1.5));
    auto y = [](const Image& img, int px, int py) {
        const std::uint8_t* p = img.pixel(px, py);
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    };
    const double c1 = 6.5025, c2 = 58.5225;
    double total = 0;
    int count = 0;
    for (int oy = 0; oy + n <= a.height; ++oy)
        for (int ox = 0; ox + n <= a.width; ++ox) {
            double mx = 0, my = 0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const double w = g[i] * g[j] / (wsum * wsum);
                    mx += w * y(a, ox + i, oy + j);
                    my += w * y(b, ox + i, oy + j);
                }
            double vx = 0, vy = 0, cxy = 0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const double w = g[i] * g[j] / (wsum * wsum);
                    const double dx = y(a, ox + i, oy + j) - mx, dy = y(b, ox + i, oy + j) - my;
                    vx += w * dx * dx;
                    vy += w * dy * dy;
                    cxy += w * dx * dy;
                }
            total += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
            ++count;
        }
    return total / count;
}

} // namespace

TEST(Ssim, IdenticalImagesScoreOne) {
    const Image a = test::noise_image(40, 30, 1);
    EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
}

TEST(Ssim, FlatImagesMatchTheClosedForm) {
    // No variance: SSIM = (2 mx my + C1) / (mx^2 + my^2 + C1) with C1 = (0.01*255)^2.
    const double c1 = 6.5025;
    for (auto [p, q] : {std::pair{100, 100}, std::pair{100, 110}, std::pair{0, 255}, std::pair{30, 200}}) {
        const double expected = (2.0 * p * q + c1) / (double(p) * p + double(q) * q + c1);
        EXPECT_NEAR(ssim(test::flat_image(32, 24, std::uint8_t(p)), test::flat_image(32, 24, std::uint8_t(q))), expected,
                    1e-9)
            << p << " " << q;
    }
}

TEST(Ssim, MatchesTheDefinitionOnNoise) {
    const Image a = test::noise_image(37, 29, 2), b = test::noise_image(37, 29, 3);
    Image c = a; // a, slightly perturbed
    Rng rng(4);
    for (std::size_t i = 0; i < c.rgba.size(); i += 4) c.rgba[i] = std::uint8_t(std::min(255u, c.rgba[i] + rng.below(30)));
    EXPECT_NEAR(ssim(a, b), reference_ssim(a, b), 1e-9);
    EXPECT_NEAR(ssim(a, c), reference_ssim(a, c), 1e-9);
    EXPECT_LT(ssim(a, b), 0.1);  // unrelated noise: almost no structure in common
    EXPECT_GT(ssim(a, c), 0.8);  // a mild perturbation keeps most of it
}

TEST(Ssim, IsSymmetricAndBounded) {
    const Image a = test::noise_image(24, 24, 5), b = test::noise_image(24, 24, 6);
    EXPECT_NEAR(ssim(a, b), ssim(b, a), 1e-12);
    EXPECT_LE(ssim(a, b), 1.0);
    EXPECT_GE(ssim(a, b), -1.0);
}

TEST(Ssim, SmallImagesUseAWindowThatFits) {
    const Image a = test::noise_image(5, 7, 7);
    EXPECT_DOUBLE_EQ(ssim(a, a), 1.0);
    EXPECT_LT(ssim(a, test::noise_image(5, 7, 8)), 0.5);
}
