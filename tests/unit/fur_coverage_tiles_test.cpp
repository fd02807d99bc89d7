// Where the reduced coat's composite shades (fur/fur_coverage_tiles.h): every
// pixel whose bilinear taps reach a covered texel lies in a part, the parts
// stay inside the rectangles, and no pixel is in two of them.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "fur/fur_coverage_tiles.h"

using namespace tribbles;

namespace {

// Whether full-resolution pixel (x, y) reads a covered texel, as the
// composite's four bilinear taps do (shaders/fur_target.frag).
bool taps_coverage(const std::vector<std::uint8_t>& rgba, int lw, int lh, float rx, float ry, int x, int y) {
    const int bx = int(std::floor((float(x) + 0.5f) / rx - 0.5f)), by = int(std::floor((float(y) + 0.5f) / ry - 0.5f));
    for (int i = 0; i < 4; ++i) {
        const int tx = std::clamp(bx + (i & 1), 0, lw - 1), ty = std::clamp(by + (i >> 1), 0, lh - 1);
        if (rgba[(std::size_t(ty) * std::size_t(lw) + std::size_t(tx)) * 4 + 3] != 0) return true;
    }
    return false;
}

int parts_holding(const std::vector<PixelRect>& parts, int x, int y) {
    int n = 0;
    for (const PixelRect& r : parts) n += x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
    return n;
}

} // namespace

TEST(FurCoverageTiles, PartsHoldEveryPixelThatTapsCoverageOnceAndStayInTheRects) {
    Rng rng(5);
    CoverageTiles tiles;
    std::vector<PixelRect> parts;
    // Half size, 0.71 of it (ratios not a whole number) and full size.
    const int sizes[][4] = {{96, 54, 192, 108}, {136, 77, 192, 108}, {192, 108, 192, 108}};
    for (int trial = 0; trial < 24; ++trial) {
        const int* s = sizes[trial % 3];
        const int lw = s[0], lh = s[1], w = s[2], h = s[3];
        // A few covered blobs, single texels among them.
        std::vector<std::uint8_t> rgba(std::size_t(lw) * std::size_t(lh) * 4, 0);
        for (int b = 0; b < 6; ++b) {
            const int cx = int(rng.uniform(0, float(lw))), cy = int(rng.uniform(0, float(lh))), r = int(rng.uniform(0, 6));
            for (int y = std::max(0, cy - r); y < std::min(lh, cy + r + 1); ++y)
                for (int x = std::max(0, cx - r); x < std::min(lw, cx + r + 1); ++x)
                    rgba[(std::size_t(y) * std::size_t(lw) + std::size_t(x)) * 4 + 3] = 1;
        }
        const std::vector<PixelRect> rects = {{0, 0, 64, 48}, {64, 16, 192, 48}, {16, 48, 144, 108}};
        tiles.build(rgba.data(), lw, lh, w, h);
        const int tile = 1 + trial % 9;
        tiles.parts(rects, tile, &parts);
        const float rx = float(w) / float(lw), ry = float(h) / float(lh);
        long composited = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int in_rects = parts_holding(rects, x, y), in_parts = parts_holding(parts, x, y);
                ASSERT_LE(in_parts, in_rects) << "a part outside the rectangles at " << x << "," << y;
                ASSERT_LE(in_parts, 1) << "pixel " << x << "," << y << " in two parts";
                if (in_rects && taps_coverage(rgba, lw, lh, rx, ry, x, y)) {
                    ASSERT_EQ(in_parts, 1) << "dropped pixel " << x << "," << y << " (trial " << trial << ", tile " << tile << ")";
                }
                composited += in_parts;
            }
        EXPECT_LT(composited, 192 * 108) << "trial " << trial << ": the parts trim nothing";
    }
}

TEST(FurCoverageTiles, NoCoverageNoParts) {
    CoverageTiles tiles;
    std::vector<std::uint8_t> rgba(64 * 36 * 4, 0);
    for (std::size_t i = 0; i < rgba.size(); i += 4) rgba[i] = rgba[i + 1] = rgba[i + 2] = 255; // colour, no coverage
    tiles.build(rgba.data(), 64, 36, 128, 72);
    std::vector<PixelRect> parts = {{1, 1, 2, 2}};
    tiles.parts({{0, 0, 128, 72}}, 8, &parts);
    EXPECT_TRUE(parts.empty());
}
