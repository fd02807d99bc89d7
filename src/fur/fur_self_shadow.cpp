#include "fur/fur_self_shadow.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tribbles {
namespace {

// The moments (S, S^2) of the layout's texels at a mip level: means over
// blocks of 2^level texels a side, as mipmapping filters them.
struct Moments {
    std::vector<float> mean, square;
};

Moments filtered_moments(const HairLayout& layout, int level) {
    Moments m;
    const int n = layout.size, block = std::min(1 << std::max(level, 0), std::max(n, 1)), side = n / block;
    const double scale = 1.0 / (65535.0 * block * block);
    for (int layer = 0; layer < 6; ++layer)
        for (int by = 0; by < side; ++by)
            for (int bx = 0; bx < side; ++bx) {
                double s = 0, s2 = 0;
                for (int y = by * block; y < (by + 1) * block; ++y)
                    for (int x = bx * block; x < (bx + 1) * block; ++x) {
                        const std::uint16_t* t = &layout.texels[((std::size_t(layer) * n + y) * n + x) * 4];
                        s += t[0];
                        s2 += t[1];
                    }
                m.mean.push_back(float(s * scale));
                m.square.push_back(float(s2 * scale));
            }
    return m;
}

} // namespace

float filtered_hair_coverage(float mean, float square, float h, const CoatMedium& m) {
    const float spread = std::sqrt(std::max(square - mean * mean, m.min_variance));
    const float share = 1.0f / (1.0f + std::exp(1.702f * (h - mean) / spread));
    return std::min(share * (1.0f + (m.tip_alpha - 1.0f) * h), m.max_coverage);
}

std::array<float, kOpticalDepthSamples> coat_optical_depth(const HairLayout& layout, const CoatMedium& m) {
    // Optical depth per unit height at kSteps heights: the mean over the
    // filtered texels of -ln(1 - coverage), as the march sums it.
    constexpr int kSteps = 128;
    const Moments texels = filtered_moments(layout, m.mip_level);
    const std::size_t count = std::max<std::size_t>(texels.mean.size(), 1);
    std::vector<double> density(kSteps, 0.0);
    for (int i = 0; i < kSteps; ++i) {
        const float h = (i + 0.5f) / kSteps;
        double sum = 0;
        for (std::size_t t = 0; t < texels.mean.size(); ++t)
            sum -= std::log(1.0 - double(filtered_hair_coverage(texels.mean[t], texels.square[t], h, m)));
        density[std::size_t(i)] = sum / double(count) * m.light_loss * m.reference_shells;
    }
    std::array<float, kOpticalDepthSamples> out{};
    for (int s = 0; s < kOpticalDepthSamples; ++s) {
        const int from = s * kSteps / (kOpticalDepthSamples - 1);
        double sum = 0;
        for (int i = from; i < kSteps; ++i) sum += density[std::size_t(i)] / kSteps;
        out[std::size_t(s)] = float(sum);
    }
    return out;
}

} // namespace tribbles
