// Where the reduced fur target works (fur/fur_screen_tiles.h): a sphere's
// pixel rectangle holds every pixel the sphere projects to, and the tiles
// come back as rectangles covering exactly the marked tiles, each pixel once.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include "core/rng.h"
#include "fur/fur_screen_tiles.h"

using namespace tribbles;

namespace {

constexpr int kWidth = 320, kHeight = 180;

bool inside(const PixelRect& r, float x, float y) { return x >= float(r.x0) && x <= float(r.x1) && y >= float(r.y0) && y <= float(r.y1); }

} // namespace

TEST(FurScreenTiles, SphereRectHoldsEveryProjectedPointAndLittleMore) {
    const glm::mat4 projection = glm::perspective(glm::radians(60.0f), float(kWidth) / kHeight, 0.05f, 100.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(0.3f, 1.0f, 3.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    Rng rng(7);
    int checked = 0;
    for (int s = 0; s < 200; ++s) {
        const glm::vec3 centre(rng.uniform(-3, 3), rng.uniform(-1, 2), rng.uniform(-6, 1));
        const float radius = rng.uniform(0.05f, 0.6f);
        const PixelRect r = sphere_pixel_rect(view, projection, centre, radius, kWidth, kHeight);
        float lo_x = 1e9f, hi_x = -1e9f, lo_y = 1e9f, hi_y = -1e9f;
        bool any = false, behind = false;
        for (int k = 0; k < 400; ++k) {
            const glm::vec3 d = glm::normalize(glm::vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)) + 1e-4f);
            const glm::vec4 clip = projection * view * glm::vec4(centre + radius * d, 1.0f);
            if (clip.w < 0.05f) behind = true;
            if (clip.w <= 0) continue;
            const float x = (clip.x / clip.w * 0.5f + 0.5f) * kWidth, y = (clip.y / clip.w * 0.5f + 0.5f) * kHeight;
            if (x < 0 || x > kWidth || y < 0 || y > kHeight) continue;
            any = true;
            ASSERT_TRUE(inside(r, x, y)) << "sphere " << s << " point " << x << "," << y;
            lo_x = std::min(lo_x, x), hi_x = std::max(hi_x, x), lo_y = std::min(lo_y, y), hi_y = std::max(hi_y, y);
        }
        if (!any || behind || lo_x < 1 || lo_y < 1 || hi_x > kWidth - 1 || hi_y > kHeight - 1) continue;
        // Wholly on screen: the rectangle is not much larger than the outline.
        ++checked;
        const float outline = (hi_x - lo_x + 2) * (hi_y - lo_y + 2);
        EXPECT_LE(float((r.x1 - r.x0) * (r.y1 - r.y0)), 2.5f * outline + 16) << "sphere " << s;
    }
    EXPECT_GT(checked, 20);
    // Off screen or behind the eye: nothing; through the near plane: everything.
    EXPECT_TRUE(sphere_pixel_rect(view, projection, glm::vec3(20, 0, 0), 0.5f, kWidth, kHeight).empty());
    EXPECT_TRUE(sphere_pixel_rect(view, projection, glm::vec3(0, 0, 8), 0.5f, kWidth, kHeight).empty());
    const PixelRect all = sphere_pixel_rect(view, projection, glm::vec3(0.3f, 1.0f, 3.0f), 0.1f, kWidth, kHeight);
    EXPECT_EQ(all, (PixelRect{0, 0, kWidth, kHeight}));
}

TEST(FurScreenTiles, RectsCoverTheMarkedTilesEachPixelOnce) {
    Rng rng(11);
    for (int trial = 0; trial < 50; ++trial) {
        ScreenTiles tiles;
        tiles.reset(kWidth, kHeight, 16);
        std::vector<PixelRect> marked;
        const int n = int(rng.uniform(0, 12));
        for (int i = 0; i < n; ++i) {
            const int x = int(rng.uniform(-40, kWidth)), y = int(rng.uniform(-40, kHeight));
            marked.push_back({x, y, x + int(rng.uniform(1, 90)), y + int(rng.uniform(1, 90))});
            tiles.mark(marked.back());
        }
        std::vector<PixelRect> rects;
        tiles.rects(&rects);
        EXPECT_EQ(tiles.any(), !rects.empty());
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                int covered = 0;
                for (const PixelRect& r : rects) covered += x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
                bool wanted = false, same_tile = false;
                for (const PixelRect& m : marked) {
                    wanted = wanted || (x >= m.x0 && x < m.x1 && y >= m.y0 && y < m.y1);
                    // the tile of (x, y) meets m
                    const int tx0 = x / 16 * 16, ty0 = y / 16 * 16;
                    same_tile = same_tile || (m.x0 < tx0 + 16 && m.x1 > tx0 && m.y0 < ty0 + 16 && m.y1 > ty0);
                }
                ASSERT_LE(covered, 1) << "pixel " << x << "," << y << " drawn twice";
                if (wanted) {
                    ASSERT_EQ(covered, 1) << "pixel " << x << "," << y << " of a marked rectangle left out";
                }
                ASSERT_EQ(covered, same_tile ? 1 : 0) << "pixel " << x << "," << y;
            }
    }
}

TEST(FurScreenTiles, OneRectangleMarksOneRectangle) {
    ScreenTiles tiles;
    tiles.reset(kWidth, kHeight, 16);
    tiles.mark({20, 30, 100, 120});
    std::vector<PixelRect> rects;
    tiles.rects(&rects);
    ASSERT_EQ(rects.size(), 1u);
    EXPECT_EQ(rects[0], (PixelRect{16, 16, 112, 128}));
    tiles.reset(kWidth, kHeight, 16);
    EXPECT_FALSE(tiles.any());
    tiles.rects(&rects);
    EXPECT_TRUE(rects.empty());
}
