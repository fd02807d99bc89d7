// Beat placement with a tempo state per beat: the dynamic-programming path
// of Ellis ("Beat tracking by dynamic programming", J. New Music Research
// 2007) with the interval to the previous beat as part of the state, so the
// tempo may move from beat to beat (a ritardando, a slow-down at the end)
// instead of being held to a grid. The state space is the beat-level form of
// the bar-pointer models' (position, tempo) pairs (Whiteley, Cemgil and
// Godsill, ISMIR 2006; Krebs, Böck and Widmer, "An efficient state-space
// model for joint tempo and meter tracking", ISMIR 2015).
#pragma once
#include <vector>

namespace tribbles::audio {

struct TempoStateCosts {
    double change = 0;  // per beat, times log(interval / previous interval)^2
    double anchor = 0;  // per beat, times min(log(interval / grid period)^2, anchor_cap)
    double anchor_cap = 0;
    // per beat, this share of the mean of `scored` over the frames searched:
    // what a beat on a random frame meets. Without it a denser path sums
    // more wherever the onsets are dense (a ritardando over eighth notes:
    // steps of 2/3 of the slowed beat, meeting beats and eighths by turns).
    double mean_onset = 0;
};

// Beat frames maximising the sum of `scored` at the beats less the costs,
// from `first` to `last` (frames; the path ends within half a beat of
// `last`). `periods` is the grid's period at every frame (tempo_path.h),
// `period` the track's. Intervals range over 0.85-1.8 of `period`.
std::vector<double> tempo_state_path(const std::vector<float>& scored, const std::vector<float>& periods,
                                     double period, int first, int last, const TempoStateCosts& costs);

} // namespace tribbles::audio
