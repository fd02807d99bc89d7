#include "fur/fur_self_shadow.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tribbles {
namespace {

// The mean and spread of the hair heights under each texel of a mip level
// as the shader reads them: from the 16-bit moments (S, S^2) mipmapping
// averages over blocks of 2^level texels a side, or the 8-bit layout's own
// levels (fur/hair_layout.h).
struct Texels {
    std::vector<float> mean, spread;
};

Texels filtered_moments(const HairLayout& layout, int level) {
    Texels m;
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
                const float mean = float(s * scale), square = float(s2 * scale);
                m.mean.push_back(mean);
                m.spread.push_back(std::sqrt(std::max(square - mean * mean, 0.0f)));
            }
    return m;
}

Texels mip8_texels(const HairLayout& layout, int level) {
    const std::vector<HairMip> mips = hair_layout_mips8(layout);
    const HairMip& mip = mips[std::size_t(std::clamp(level, 0, int(mips.size()) - 1))];
    Texels m;
    for (std::size_t i = 0; i < mip.texels.size(); i += 4) {
        m.mean.push_back(mip.texels[i] / 255.0f);
        m.spread.push_back(mip.texels[i + 1] / 255.0f);
    }
    return m;
}

} // namespace

float filtered_hair_coverage(float mean, float spread, float h, const CoatMedium& m) {
    const float share = 1.0f / (1.0f + std::exp(1.702f * (h - mean) / std::max(spread, m.min_spread)));
    return std::min(share * (1.0f + (m.tip_alpha - 1.0f) * h), m.max_coverage);
}

std::array<float, kOpticalDepthSamples> coat_optical_depth(const HairLayout& layout, const CoatMedium& m) {
    // Optical depth per unit height at kSteps heights: the mean over the
    // filtered texels of -ln(1 - coverage), as the march sums it.
    constexpr int kSteps = 128;
    const Texels texels = m.hair_bits == 8 ? mip8_texels(layout, m.mip_level) : filtered_moments(layout, m.mip_level);
    const std::size_t count = std::max<std::size_t>(texels.mean.size(), 1);
    std::vector<double> density(kSteps, 0.0);
    for (int i = 0; i < kSteps; ++i) {
        const float h = (i + 0.5f) / kSteps;
        double sum = 0;
        for (std::size_t t = 0; t < texels.mean.size(); ++t)
            sum -= std::log(1.0 - double(filtered_hair_coverage(texels.mean[t], texels.spread[t], h, m)));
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
