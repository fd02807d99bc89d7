#include "audio/analysis/tempo_state_path.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tribbles::audio {
namespace {

// The intervals a beat may follow its predecessor by, as shares of the
// track's period, and how far one interval may move from the previous one.
// Only down to 0.85: music slows (a ritardando, a fermata's approach) by far
// more than it speeds up within a few beats, and below it lies the half beat
// of a slowed tempo, where the onsets of a denser path always sum higher.
constexpr double kShortest = 0.85, kLongest = 1.8, kMostChange = 0.2;

} // namespace

std::vector<double> tempo_state_path(const std::vector<float>& scored, const std::vector<float>& periods,
                                     double period, int first, int last, const TempoStateCosts& costs) {
    const int n = int(scored.size());
    std::vector<double> beats;
    if (n == 0 || period < 4 || first >= n || last < first) return beats;
    const int dmin = std::max(2, int(std::floor(kShortest * period))), dmax = int(std::ceil(kLongest * period));
    const int states = dmax - dmin + 1;
    const int start = std::max(0, first - int(period / 2)), stop = std::min(n - 1, last + int(period / 2));
    std::vector<double> log_d(std::size_t(dmax + 1), 0.0);
    for (int d = 1; d <= dmax; ++d) log_d[std::size_t(d)] = std::log(double(d));
    // The change cost from each interval e to each d, by row d: e runs over
    // [lo[d], hi[d]] (within kMostChange of d).
    const int width = 2 * int(std::lround(kMostChange * dmax)) + 1;
    std::vector<int> lo(static_cast<std::size_t>(states)), hi(static_cast<std::size_t>(states));
    std::vector<float> change(static_cast<std::size_t>(states * width));
    for (int d = dmin; d <= dmax; ++d) {
        const int reach = std::max(1, int(std::lround(kMostChange * d))), r = d - dmin;
        lo[std::size_t(r)] = std::max(dmin, d - reach), hi[std::size_t(r)] = std::min(dmax, d + reach);
        for (int e = lo[std::size_t(r)]; e <= hi[std::size_t(r)]; ++e) {
            const double x = log_d[std::size_t(d)] - log_d[std::size_t(e)];
            change[std::size_t(r * width + e - lo[std::size_t(r)])] = float(costs.change * x * x);
        }
    }
    // Scores of the last dmax + 1 frames (a ring), back-pointers of every
    // frame from start to stop.
    const int ring = dmax + 1;
    std::vector<float> score(std::size_t(ring * states), 0.0f);
    std::vector<std::int16_t> back(std::size_t(stop - start + 1) * std::size_t(states), -1); // -1: path starts
    double sum = 0;
    for (int i = start; i <= stop; ++i) sum += scored[std::size_t(i)];
    const double beat_cost = costs.mean_onset * sum / double(stop - start + 1);
    double best_end = -1e300;
    int end_i = -1, end_d = -1;
    for (int i = start; i <= stop; ++i) {
        const double log_p = std::log(double(periods[std::size_t(i)]));
        float* row = &score[std::size_t((i % ring) * states)];
        for (int d = dmin; d <= dmax; ++d) {
            const int r = d - dmin;
            float best = 0; // a path may start at any frame
            int arg = -1;
            if (i - d >= start) {
                const int e0 = lo[std::size_t(r)], count = hi[std::size_t(r)] - e0 + 1;
                const float* prev = &score[std::size_t(((i - d) % ring) * states + e0 - dmin)];
                const float* cost = &change[std::size_t(r * width)];
                for (int k = 0; k < count; ++k) {
                    const float v = prev[k] - cost[k];
                    if (v > best) best = v, arg = e0 + k;
                }
            }
            const double a = log_d[std::size_t(d)] - log_p;
            const double anchor = costs.anchor * std::min(a * a, costs.anchor_cap);
            const double s = scored[std::size_t(i)] - beat_cost + best - anchor;
            row[r] = float(s);
            back[std::size_t(i - start) * std::size_t(states) + std::size_t(r)] = std::int16_t(arg);
            if (i >= last - int(period / 2) && s > best_end) best_end = s, end_i = i, end_d = d;
        }
    }
    for (int i = end_i, d = end_d; i >= start && d > 0;) {
        beats.push_back(i);
        const int prev = back[std::size_t(i - start) * std::size_t(states) + std::size_t(d - dmin)];
        if (prev < 0) break;
        i -= d, d = prev;
    }
    std::reverse(beats.begin(), beats.end());
    return beats;
}

} // namespace tribbles::audio
