#include "fur/fur_coverage_tiles.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

void CoverageTiles::build(const std::uint8_t* rgba, int low_width, int low_height, int full_width, int full_height) {
    width_ = std::max(low_width, 0);
    height_ = std::max(low_height, 0);
    ratio_x_ = width_ > 0 ? float(full_width) / float(width_) : 1.0f;
    ratio_y_ = height_ > 0 ? float(full_height) / float(height_) : 1.0f;
    const std::size_t stride = std::size_t(width_) + 1;
    sums_.assign(stride * (std::size_t(height_) + 1), 0);
    for (int y = 0; y < height_; ++y) {
        std::uint32_t row = 0;
        const std::uint8_t* texel = rgba + std::size_t(y) * std::size_t(width_) * 4;
        for (int x = 0; x < width_; ++x) {
            row += texel[std::size_t(x) * 4 + 3] != 0;
            sums_[(std::size_t(y) + 1) * stride + std::size_t(x) + 1] = sums_[std::size_t(y) * stride + std::size_t(x) + 1] + row;
        }
    }
}

void CoverageTiles::taps(int first, int last, float ratio, int size, int* lo, int* hi) {
    // As the composite: texel centres at (pixel + 0.5) / ratio - 0.5, taps
    // floor() and floor() + 1, clamped; a margin for the shader's rounding.
    const float margin = 1e-3f;
    *lo = std::clamp(int(std::floor((float(first) + 0.5f) / ratio - 0.5f - margin)), 0, size - 1);
    *hi = std::clamp(int(std::floor((float(last) + 0.5f) / ratio - 0.5f + margin)) + 1, 0, size - 1);
}

bool CoverageTiles::reaches(const PixelRect& r) const {
    if (r.empty() || width_ <= 0 || height_ <= 0) return false;
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    taps(r.x0, r.x1 - 1, ratio_x_, width_, &x0, &x1);
    taps(r.y0, r.y1 - 1, ratio_y_, height_, &y0, &y1);
    const std::size_t stride = std::size_t(width_) + 1;
    const auto at = [&](int x, int y) { return sums_[std::size_t(y) * stride + std::size_t(x)]; };
    return at(x1 + 1, y1 + 1) + at(x0, y0) != at(x0, y1 + 1) + at(x1 + 1, y0);
}

void CoverageTiles::parts(const std::vector<PixelRect>& rects, int tile, std::vector<PixelRect>* parts) {
    tile = std::max(tile, 1);
    runs_.begin(parts);
    for (const PixelRect& r : rects) {
        for (int y0 = r.y0; y0 < r.y1; y0 += tile) {
            const int y1 = std::min(r.y1, y0 + tile);
            const auto reaches_tile = [&](int x) { return reaches({x, y0, std::min(r.x1, x + tile), y1}); };
            for (int x = r.x0; x < r.x1;) {
                if (!reaches_tile(x)) {
                    x += tile;
                    continue;
                }
                int end = x;
                while (end < r.x1 && reaches_tile(end)) end += tile;
                runs_.add(x, std::min(r.x1, end), y0, y1);
                x = end;
            }
            runs_.end_band();
        }
        runs_.end_band(); // the next rectangle's runs start afresh
    }
}

} // namespace tribbles
