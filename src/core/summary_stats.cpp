#include "core/summary_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tribbles {

static double nearest_rank(const std::vector<double>& sorted, double p) {
    const std::size_t n = sorted.size();
    std::size_t rank = std::size_t(std::ceil(p * double(n)));
    rank = std::min(n, std::max<std::size_t>(1, rank));
    return sorted[rank - 1];
}

Summary summarize(std::vector<double> samples) {
    Summary s;
    if (samples.empty()) return s;
    std::sort(samples.begin(), samples.end());
    s.median = nearest_rank(samples, 0.5);
    s.p95 = nearest_rank(samples, 0.95);
    s.max = samples.back();
    s.mean = std::accumulate(samples.begin(), samples.end(), 0.0) / double(samples.size());
    return s;
}

} // namespace tribbles
