#include "fur/fur_self_shadow.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tribbles {

std::array<float, kOpticalDepthSamples> coat_optical_depth(const HairLayout& layout, const CoatMedium& m) {
    // Optical depth per unit height at `steps` heights: the mean over texels
    // of -ln(1 - coverage), a texel's coverage being its hair's (crisp at
    // the finest level) times the taper toward the tip.
    constexpr int kSteps = 128;
    // Texels by the height of their hair, in 1/kSteps bins: those in bins
    // above step i reach past its middle.
    std::vector<double> taller(kSteps + 1, 0.0);
    const std::size_t texels = layout.texels.size() / 4;
    for (std::size_t t = 0; t < texels; ++t)
        taller[std::min<std::size_t>(std::size_t(layout.texels[t * 4] * double(kSteps) / 65535.0), kSteps)] += 1;
    for (int i = kSteps - 1; i >= 0; --i) taller[std::size_t(i)] += taller[std::size_t(i) + 1];
    std::vector<double> density(kSteps, 0.0);
    for (int i = 0; i < kSteps; ++i) {
        const float h = (i + 0.5f) / kSteps;
        const float c = std::min((1.0f + (m.tip_alpha - 1.0f) * h), m.max_coverage);
        const double share = taller[std::size_t(i) + 1] / double(std::max<std::size_t>(texels, 1));
        density[std::size_t(i)] = -std::log(1.0 - double(c)) * share * m.light_loss * m.reference_shells;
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
