#include "audio/analysis/beat_eval.h"

#include <algorithm>
#include <cmath>

namespace tribbles::audio {
namespace {

constexpr double kContinuityTolerance = 0.175; // of the true beat interval, for phase and for period
constexpr double kPScoreWindow = 0.2;           // of the median true interval
constexpr double kTempoTolerance = 0.04;

std::vector<double> after(const std::vector<double>& beats, double skip_s) {
    return {std::lower_bound(beats.begin(), beats.end(), skip_s), beats.end()};
}

double median_interval(const std::vector<double>& beats) {
    std::vector<double> d;
    for (std::size_t i = 1; i < beats.size(); ++i) d.push_back(beats[i] - beats[i - 1]);
    if (d.empty()) return 0;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return d[d.size() / 2];
}

bool tempo_close(double bpm, double truth) { return truth > 0 && std::fabs(bpm - truth) <= kTempoTolerance * truth; }

} // namespace

BeatScore score_beats(const std::vector<double>& detected, const std::vector<double>& truth, double tolerance_s) {
    BeatScore s;
    s.detected = int(detected.size());
    s.truth = int(truth.size());
    // Two pointers: with the tolerance below half a beat period, matching
    // each detection to the earliest unmatched true beat in reach is optimal.
    std::size_t j = 0;
    for (double d : detected) {
        while (j < truth.size() && truth[j] < d - tolerance_s) ++j;
        if (j < truth.size() && std::fabs(truth[j] - d) <= tolerance_s) {
            ++s.hits;
            ++j;
        }
    }
    if (s.detected > 0) s.precision = double(s.hits) / s.detected;
    if (s.truth > 0) s.recall = double(s.hits) / s.truth;
    if (s.hits > 0) s.f = 2 * s.precision * s.recall / (s.precision + s.recall);
    if (s.truth == 0 && s.detected == 0) s.f = s.precision = s.recall = 1;
    return s;
}

std::vector<double> double_tempo(const std::vector<double>& beats) {
    std::vector<double> out;
    for (std::size_t i = 0; i < beats.size(); ++i) {
        out.push_back(beats[i]);
        if (i + 1 < beats.size()) out.push_back(0.5 * (beats[i] + beats[i + 1]));
    }
    return out;
}

std::vector<double> half_tempo(const std::vector<double>& beats, int phase) {
    std::vector<double> out;
    for (std::size_t i = std::size_t(phase); i < beats.size(); i += 2) out.push_back(beats[i]);
    return out;
}

std::vector<double> off_beats(const std::vector<double>& beats) {
    std::vector<double> out;
    for (std::size_t i = 0; i + 1 < beats.size(); ++i) out.push_back(0.5 * (beats[i] + beats[i + 1]));
    return out;
}

// As mir_eval.beat.continuity: each detected beat is matched to its nearest
// true beat (each used once); it is correct if its distance and its interval
// to the previous detection (the next one for the first) are both within
// 17.5% of the true interval around that true beat.
double continuity_total(const std::vector<double>& det, const std::vector<double>& ref) {
    if (det.size() < 2 || ref.size() < 2) return 0;
    std::vector<char> used(ref.size(), 0);
    int correct = 0;
    for (std::size_t m = 0; m < det.size(); ++m) {
        const auto it = std::lower_bound(ref.begin(), ref.end(), det[m]);
        std::size_t j = std::size_t(it - ref.begin());
        if (j == ref.size() || (j > 0 && det[m] - ref[j - 1] <= ref[j] - det[m])) --j;
        if (used[j]) continue;
        const bool first = m == 0 || j == 0;
        const double ref_interval = first && j + 1 < ref.size() ? ref[j + 1] - ref[j] : ref[j] - ref[j - 1];
        const double det_interval = first && m + 1 < det.size() ? det[m + 1] - det[m] : det[m] - det[m - 1];
        if (ref_interval <= 0) continue;
        const double phase = std::fabs(det[m] - ref[j]) / ref_interval;
        const double period = std::fabs(1 - det_interval / ref_interval);
        if (phase < kContinuityTolerance && period < kContinuityTolerance) {
            used[j] = 1;
            ++correct;
        }
    }
    return double(correct) / double(std::max(det.size(), ref.size()));
}

double p_score(const std::vector<double>& det, const std::vector<double>& ref) {
    if (det.empty() || ref.empty()) return 0;
    const double window = kPScoreWindow * median_interval(ref);
    // Every (true, detected) pair within the window counts, as the
    // cross-correlation of the two impulse trains over +-window does.
    long pairs = 0;
    std::size_t lo = 0;
    for (double r : ref) {
        while (lo < det.size() && det[lo] < r - window) ++lo;
        for (std::size_t k = lo; k < det.size() && det[k] <= r + window; ++k) ++pairs;
    }
    return double(pairs) / double(std::max(det.size(), ref.size()));
}

BeatEvaluation evaluate_beats(const std::vector<double>& detected_all, const std::vector<double>& truth_all,
                              double detected_bpm, double skip_s) {
    BeatEvaluation e;
    const std::vector<double> det = after(detected_all, skip_s), ref = after(truth_all, skip_s);
    const double interval = median_interval(ref);
    e.true_bpm = interval > 0 ? 60.0 / interval : 0;
    e.f = score_beats(det, ref).f;
    e.f_allowed = e.f;
    for (const std::vector<double>& v : {double_tempo(ref), half_tempo(ref, 0), half_tempo(ref, 1)})
        e.f_allowed = std::max(e.f_allowed, score_beats(det, v).f);
    e.cmlt = continuity_total(det, ref);
    e.amlt = e.cmlt;
    for (const std::vector<double>& v : {off_beats(ref), double_tempo(ref), half_tempo(ref, 0), half_tempo(ref, 1)})
        e.amlt = std::max(e.amlt, continuity_total(det, v));
    e.p_score = p_score(det, ref);
    e.tempo_annotated = tempo_close(detected_bpm, e.true_bpm);
    e.tempo_allowed = e.tempo_annotated;
    for (double k : {2.0, 3.0, 0.5, 1.0 / 3.0}) e.tempo_allowed = e.tempo_allowed || tempo_close(detected_bpm, k * e.true_bpm);
    return e;
}

} // namespace tribbles::audio
