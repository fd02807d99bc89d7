#include "fur/fur_depth_reduce.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

float unorm24_depth(std::uint32_t packed) {
    // As llvmpipe converts a 24-bit normalised value: one multiply by the
    // float nearest 1 / (2^24 - 1).
    return float(packed >> 8) * (1.0f / 16777215.0f);
}

void reduce_nearest_depth(const PackedDepth& depth, int low_width, int low_height, const PixelRect& rect,
                          float projection22, float projection32, float* rg) {
    const float rx = float(depth.width) / float(low_width), ry = float(depth.height) / float(low_height);
    const int span = int(std::ceil(std::max(rx, ry)));
    const auto first_of = [](int low, float ratio) { return int(std::ceil(float(low) * ratio - 0.5f)); };
    for (int y = std::max(rect.y0, 0); y < std::min(rect.y1, low_height); ++y) {
        const int fy = first_of(y, ry), ly = std::min(std::max(first_of(y + 1, ry) - 1, fy), depth.height - 1); // GLSL's clamp
        for (int x = std::max(rect.x0, 0); x < std::min(rect.x1, low_width); ++x) {
            const int fx = first_of(x, rx), lx = std::min(std::max(first_of(x + 1, rx) - 1, fx), depth.width - 1);
            std::uint32_t nearest = 0xFFFFFF00u; // depth 1
            for (int j = 0; j < span; ++j) {
                const std::uint32_t* row = depth.texels + std::size_t(std::min(fy + j, ly)) * std::size_t(depth.width);
                for (int i = 0; i < span; ++i) nearest = std::min(nearest, row[std::min(fx + i, lx)] & 0xFFFFFF00u);
            }
            const float z = unorm24_depth(nearest);
            float* out = rg + (std::size_t(y) * std::size_t(low_width) + std::size_t(x)) * 2;
            out[0] = z;
            out[1] = projection32 / (2.0f * z - 1.0f + projection22);
        }
    }
}

} // namespace tribbles
