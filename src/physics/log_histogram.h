// Quantiles of an unbounded stream (step times over an hour-long run) in
// constant memory and without allocation: counts in logarithmically spaced
// bins, 64 per decade (3.7% wide), so a median is within about 2% of exact.
#pragma once
#include <array>
#include <cstdint>

namespace tribbles {

class LogHistogram {
public:
    static constexpr double kMin = 1e-4, kMax = 1e4; // covered range; outside values land in the end bins
    static constexpr int kBinsPerDecade = 64;
    static constexpr int kBins = 8 * kBinsPerDecade;

    void add(double x);
    std::uint64_t count() const { return count_; }
    double max() const { return max_; }
    // The q-quantile (0..1), geometric centre of its bin; 0 when empty.
    double quantile(double q) const;

private:
    std::array<std::uint64_t, kBins> bins_{};
    std::uint64_t count_ = 0;
    double max_ = 0;
};

} // namespace tribbles
