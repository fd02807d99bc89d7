#include "audio/analysis/tempo_path.h"

#include <algorithm>
#include <cmath>

namespace tribbles::audio {
namespace {

constexpr double kWindowSeconds = 8, kHopSeconds = 1;
constexpr int kStepsPerOctave = 48;
constexpr double kRangeOctaves = 0.38;   // +-30% of the track's period
constexpr double kStepCost = 0.1;         // per grid step, against comb scores normalised to 1 in each window
// The track's own period (refined on the whole track, finer than the grid)
// gets this much: a window leaves it only where its evidence is clearly
// better, not for a grid step's worth of noise.
constexpr double kTrackPeriodBonus = 0.15;

// The largest r within +-radius of lag.
double peak_near(const std::vector<double>& r, double lag, int radius) {
    const int c = int(std::lround(lag));
    double best = 0;
    for (int l = c - radius; l <= c + radius; ++l)
        if (l > 0 && l < int(r.size())) best = std::max(best, r[std::size_t(l)]);
    return best;
}

} // namespace

std::vector<double> autocorrelation(const float* o, int n, int max_lag) {
    std::vector<double> r(std::size_t(max_lag + 1), 0.0);
    for (int l = 0; l <= max_lag && l < n; ++l) {
        // Four partial sums: a reduction the compiler can vectorise.
        double s[4] = {0, 0, 0, 0};
        const float* b = o + l;
        const int m = n - l;
        int i = 0;
        for (; i + 4 <= m; i += 4)
            for (int k = 0; k < 4; ++k) s[k] += double(o[i + k]) * b[i + k];
        for (; i < m; ++i) s[0] += double(o[i]) * b[i];
        r[std::size_t(l)] = (s[0] + s[1] + s[2] + s[3]) / m;
    }
    return r;
}

double comb_score(const std::vector<double>& r, double period) {
    // A period at 3:2 of the beat (a dotted rhythm) peaks once, but its
    // multiples miss the bar.
    double s = 0;
    for (int k = 1; k <= 4; ++k) s += peak_near(r, k * period, k) / 4;
    return s;
}

double ternary_excess(const std::vector<double>& r, double period) {
    return std::max(0.0, peak_near(r, period / 3, 1) - peak_near(r, period / 2, 1));
}

std::vector<float> local_periods(const std::vector<float>& o, double period, double rate) {
    const int n = int(o.size());
    const int window = int(kWindowSeconds * rate), hop = std::max(1, int(kHopSeconds * rate));
    const int range = int(kRangeOctaves * kStepsPerOctave), states = 2 * range + 1;
    std::vector<double> grid(static_cast<std::size_t>(states));
    for (int s = 0; s < states; ++s) grid[std::size_t(s)] = period * std::exp2(double(s - range) / kStepsPerOctave);
    const int max_lag = int(std::ceil(4 * grid.back())) + 4;
    if (n < 2 * window || period < 2) return std::vector<float>(std::size_t(n), float(period));

    // Viterbi over the windows: score[s] the best path ending in state s.
    const int windows = (n - window) / hop + 1;
    std::vector<double> score(std::size_t(states), 0.0), next(static_cast<std::size_t>(states));
    std::vector<int> back(std::size_t(windows * states), 0);
    for (int w = 0; w < windows; ++w) {
        const std::vector<double> r = autocorrelation(o.data() + std::size_t(w * hop), window, max_lag);
        std::vector<double> e(static_cast<std::size_t>(states));
        double top = 1e-12;
        for (int s = 0; s < states; ++s) top = std::max(top, e[std::size_t(s)] = comb_score(r, grid[std::size_t(s)]));
        for (int s = 0; s < states; ++s) {
            int arg = s;
            double best = -1e300;
            for (int p = 0; p < states; ++p) {
                const double v = score[std::size_t(p)] - kStepCost * std::abs(p - s);
                if (v > best) best = v, arg = p;
            }
            next[std::size_t(s)] = best + e[std::size_t(s)] / top + (s == range ? kTrackPeriodBonus : 0.0);
            back[std::size_t(w * states + s)] = arg;
        }
        score.swap(next);
    }
    std::vector<int> path(static_cast<std::size_t>(windows));
    path.back() = int(std::max_element(score.begin(), score.end()) - score.begin());
    for (int w = windows - 1; w > 0; --w) path[std::size_t(w - 1)] = back[std::size_t(w * states + path[std::size_t(w)])];

    // Each window's period holds at its centre; linear between centres.
    std::vector<float> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double x = std::clamp((i - window / 2.0) / hop, 0.0, double(windows - 1));
        const int w = std::min(int(x), windows - 2 < 0 ? 0 : windows - 2);
        const double f = windows > 1 ? x - w : 0;
        const double a = grid[std::size_t(path[std::size_t(w)])];
        const double b = grid[std::size_t(path[std::size_t(std::min(w + 1, windows - 1))])];
        out[std::size_t(i)] = float(a + f * (b - a));
    }
    return out;
}

} // namespace tribbles::audio
