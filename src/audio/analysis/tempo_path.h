// The tempo as it changes through a track: a tempo-varying grid for the
// dynamic-programming beat tracker. The onsets are cut into 8 s windows
// (1 s apart); in each, a comb over the autocorrelation (the period and its
// multiples up to a bar) scores beat periods within +-30% of the track's
// period, on a grid of 1/48 octave; a Viterbi path through the windows
// (each step of the grid costs a little, so the tempo moves only where the
// music does) gives the period of every window, interpolated to every
// envelope frame. The hidden-Markov tempo path of Klapuri, Eronen and Astola
// ("Analysis of the meter of acoustic musical signals", IEEE TASLP 2006) and
// Böck, Krebs and Widmer ("A multi-model approach to beat tracking
// considering heterogeneous music styles", ISMIR 2014), cut down to what a
// track with a few tempo changes needs.
#pragma once
#include <vector>

namespace tribbles::audio {

// The autocorrelation r[l] = mean of o[i] o[i+l] over [begin, end), lags 0..max_lag.
std::vector<double> autocorrelation(const float* o, int count, int max_lag);

// How well `period` explains the periodicity r: r at the period and its
// multiples (2, 3 and 4 beats), as Davies and Plumbley's comb filter
// ("Context-dependent beat tracking of musical audio", IEEE TASLP 2007).
double comb_score(const std::vector<double>& r, double period);

// How much more r repeats at a third of `period` than at its half (0 where
// not): a period that groups a faster pulse in threes, not twos. Klapuri et
// al. (2006) weigh the tactus against its tatum in the same spirit: most
// music divides the beat in two.
double ternary_excess(const std::vector<double>& r, double period);

// The beat period (envelope frames) at every envelope frame, near `period`.
std::vector<float> local_periods(const std::vector<float>& onsets, double period, double frame_rate);

} // namespace tribbles::audio
