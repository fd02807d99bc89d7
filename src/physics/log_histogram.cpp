#include "physics/log_histogram.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

void LogHistogram::add(double x) {
    if (!(x == x)) return; // NaN: not a time
    const double decades = std::log10(std::max(x, kMin) / kMin);
    const int bin = std::clamp(int(decades * kBinsPerDecade), 0, kBins - 1);
    ++bins_[std::size_t(bin)];
    ++count_;
    max_ = std::max(max_, x);
}

double LogHistogram::quantile(double q) const {
    if (count_ == 0) return 0;
    // Nearest rank, as summarize() does for whole samples.
    const std::uint64_t rank = std::uint64_t(std::ceil(std::clamp(q, 0.0, 1.0) * double(count_)));
    std::uint64_t seen = 0;
    for (int i = 0; i < kBins; ++i) {
        seen += bins_[std::size_t(i)];
        if (seen >= std::max<std::uint64_t>(rank, 1))
            return kMin * std::pow(10.0, (i + 0.5) / kBinsPerDecade);
    }
    return max_;
}

} // namespace tribbles
