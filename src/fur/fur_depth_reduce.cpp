#include "fur/fur_depth_reduce.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

float unorm24_depth(std::uint32_t packed) {
    // As llvmpipe converts a 24-bit normalised value: one multiply by the
    // float nearest 1 / (2^24 - 1).
    return float(packed >> 8) * (1.0f / 16777215.0f);
}

void NearestDepthReduce::run(const PackedDepth& depth, int low_width, int low_height, const PixelRect& rect,
                             float projection22, float projection32, float* rg) {
    const float rx = float(depth.width) / float(low_width), ry = float(depth.height) / float(low_height);
    const int span = int(std::ceil(std::max(rx, ry)));
    const int x0 = std::max(rect.x0, 0), x1 = std::min(rect.x1, low_width), n = x1 - x0;
    const int y0 = std::max(rect.y0, 0), y1 = std::min(rect.y1, low_height);
    if (n <= 0 || y1 <= y0) return;
    // The full-resolution pixels under texel t along an axis: from
    // ceil(t ratio - 0.5) on, span of them, each clamped to the last one
    // under it (GLSL's clamp: min(max())); the columns' worked out once.
    const auto first_of = [](int low, float ratio) { return int(std::ceil(float(low) * ratio - 0.5f)); };
    const auto tap = [&](int t, float ratio, int size, int k) {
        const int first = first_of(t, ratio), last = std::min(std::max(first_of(t + 1, ratio) - 1, first), size - 1);
        return std::min(first + k, last);
    };
    columns_.resize(std::size_t(n) * std::size_t(span));
    for (int x = 0; x < n; ++x)
        for (int i = 0; i < span; ++i) columns_[std::size_t(x * span + i)] = tap(x0 + x, rx, depth.width, i);
    nearest_.resize(std::size_t(n));
    for (int y = y0; y < y1; ++y) {
        std::fill(nearest_.begin(), nearest_.end(), 0xFFFFFF00u); // depth 1
        for (int j = 0; j < span; ++j) {
            const std::uint32_t* row = depth.texels + std::size_t(tap(y, ry, depth.height, j)) * std::size_t(depth.width);
            for (int x = 0; x < n; ++x)
                for (int i = 0; i < span; ++i)
                    nearest_[std::size_t(x)] = std::min(nearest_[std::size_t(x)], row[columns_[std::size_t(x * span + i)]] & 0xFFFFFF00u);
        }
        float* out = rg + (std::size_t(y) * std::size_t(low_width) + std::size_t(x0)) * 2;
        for (int x = 0; x < n; ++x) {
            const float z = unorm24_depth(nearest_[std::size_t(x)]);
            out[x * 2] = z;
            out[x * 2 + 1] = projection32 / (2.0f * z - 1.0f + projection22);
        }
    }
}

} // namespace tribbles
