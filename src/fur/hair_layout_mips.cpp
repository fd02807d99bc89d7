#include <algorithm>
#include <cmath>

#include "fur/hair_layout.h"

namespace tribbles {
namespace {

// Sums over a block of full-resolution texels: of S, S^2, variation, phase.
struct Sums {
    double s = 0, s2 = 0, b = 0, a = 0;
};

std::uint8_t to_unorm8(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

HairMip encode(const std::vector<Sums>& sums, int size, double count) {
    HairMip m;
    m.size = size;
    m.texels.resize(sums.size() * 4);
    for (std::size_t i = 0; i < sums.size(); ++i) {
        const Sums& t = sums[i];
        const double mean = t.s / count;
        m.texels[i * 4 + 0] = to_unorm8(mean);
        m.texels[i * 4 + 1] = to_unorm8(std::sqrt(std::max(t.s2 / count - mean * mean, 0.0)));
        m.texels[i * 4 + 2] = to_unorm8(t.b / count);
        m.texels[i * 4 + 3] = to_unorm8(t.a / count);
    }
    return m;
}

} // namespace

std::vector<HairMip> hair_layout_mips8(const HairLayout& layout) {
    // Level 0's sums are the texels themselves; each next level adds up four.
    int size = layout.size;
    std::vector<Sums> sums(std::size_t(6) * size * size);
    for (std::size_t i = 0; i < sums.size(); ++i) {
        const std::uint16_t* t = &layout.texels[i * 4];
        const double s = t[0] / 65535.0;
        sums[i] = {s, s * s, t[2] / 65535.0, t[3] / 65535.0};
    }
    std::vector<HairMip> mips;
    double count = 1;
    for (;;) {
        mips.push_back(encode(sums, size, count));
        if (size <= 1) break;
        const int half = size / 2;
        std::vector<Sums> next(std::size_t(6) * half * half);
        for (int layer = 0; layer < 6; ++layer)
            for (int y = 0; y < half; ++y)
                for (int x = 0; x < half; ++x) {
                    Sums& o = next[(std::size_t(layer) * half + y) * half + x];
                    for (int k = 0; k < 4; ++k) {
                        const Sums& c = sums[(std::size_t(layer) * size + 2 * y + k / 2) * size + 2 * x + k % 2];
                        o.s += c.s, o.s2 += c.s2, o.b += c.b, o.a += c.a;
                    }
                }
        sums.swap(next);
        size = half;
        count *= 4;
    }
    return mips;
}

} // namespace tribbles
