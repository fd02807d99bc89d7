#include "audio/analysis/beat_eval.h"

#include <cmath>

namespace tribbles::audio {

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

} // namespace tribbles::audio
