// The sine relief (the room's normal map): tileable, normals consistent with
// the height, the image encodes unit normals facing out and the height.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/rng.h"
#include "material/sine_relief.h"

using namespace tribbles;

TEST(SineRelief, TilesSeamlessly) {
    const SineRelief r;
    Rng rng(3);
    for (int i = 0; i < 2000; ++i) {
        const glm::vec2 uv(rng.uniform(), rng.uniform());
        EXPECT_NEAR(r.height(uv), r.height(uv + glm::vec2(1, 0)), 1e-5f);
        EXPECT_NEAR(r.height(uv), r.height(uv + glm::vec2(0, -3)), 1e-5f);
        EXPECT_LT(glm::distance(r.normal(uv), r.normal(uv + glm::vec2(2, 1))), 1e-3f);
    }
    // Across the seam itself the height is continuous (the groove).
    EXPECT_NEAR(r.height({0.9999f, 0.3f}), r.height({0.0001f, 0.3f}), 1e-3f * r.max_height());
}

TEST(SineRelief, NormalsMatchTheHeight) {
    const SineRelief r;
    Rng rng(4);
    const float h = 1e-4f;
    int checked = 0;
    for (int i = 0; i < 4000; ++i) {
        const glm::vec2 uv(rng.uniform(), rng.uniform());
        // Skip the crease at the groove, where the slope jumps.
        const auto near_groove = [&](float x) { return std::min(x, 1 - x) < 3 * h; };
        if (near_groove(uv.x) || near_groove(uv.y)) continue;
        const glm::vec2 fd((r.height(uv + glm::vec2(h, 0)) - r.height(uv - glm::vec2(h, 0))) / (2 * h),
                           (r.height(uv + glm::vec2(0, h)) - r.height(uv - glm::vec2(0, h))) / (2 * h));
        ASSERT_LT(glm::distance(fd, r.gradient(uv)), 2e-3f) << uv.x << " " << uv.y;
        ++checked;
    }
    EXPECT_GT(checked, 3500);
}

TEST(SineRelief, ImageHoldsUnitNormalsAndHeight) {
    const SineRelief r;
    const Image img = make_sine_relief_image(r, 64);
    ASSERT_EQ(img.width, 64);
    ASSERT_EQ(img.height, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const std::uint8_t* p = img.pixel(x, y);
            const glm::vec3 n = glm::vec3(p[0], p[1], p[2]) / 127.5f - 1.0f;
            ASSERT_NEAR(glm::length(n), 1.0f, 0.02f) << x << " " << y;
            ASSERT_GT(n.z, 0.5f) << "normals face out of the surface";
        }
    // Groove (the tile's edge) low, top (its middle) high.
    EXPECT_LT(img.pixel(0, 0)[3], 40);
    EXPECT_GT(img.pixel(32, 32)[3], 200);
    // The bevel leans away from the tile's middle: at the left edge the normal points to -u.
    EXPECT_LT(int(img.pixel(1, 32)[0]), 128 - 20);
    EXPECT_GT(int(img.pixel(62, 32)[0]), 128 + 20);
}
