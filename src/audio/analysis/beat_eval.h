// Beat-tracking accuracy as in MIREX: a detected beat is a hit if it lies
// within a tolerance (70 ms) of a true beat not matched yet; F = 2PR/(P+R).
#pragma once
#include <vector>

namespace tribbles::audio {

struct BeatScore {
    double f = 0, precision = 0, recall = 0;
    int hits = 0, detected = 0, truth = 0;
};

// Both lists sorted ascending, in seconds.
BeatScore score_beats(const std::vector<double>& detected, const std::vector<double>& truth,
                      double tolerance_s = 0.07);

} // namespace tribbles::audio
