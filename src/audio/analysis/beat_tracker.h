// Tempo and beat times from onset envelopes: autocorrelation, combed over
// each period's multiples and weighted by a tempo prior, proposes beat
// periods; the backbeat (snare on beats 2 and 4) picks the metrical level and
// the phase among them where there is one; Ellis's dynamic-programming
// tracker ("Beat tracking by dynamic programming", J. New Music Research
// 2007) places the beats on a tempo-varying grid (tempo_path.h).
#pragma once
#include <vector>

namespace tribbles::audio {

// The tempo range searched.
constexpr double kMinBpm = 60, kMaxBpm = 200;

// Onset envelopes of one track, normalised (normalise_onsets).
struct OnsetSet {
    const std::vector<float>* all;   // every band
    const std::vector<float>* snare; // 1-5 kHz: snares, claps
    const std::vector<float>* low;   // below 200 Hz: kick, bass
    const std::vector<float>* level_db; // frame power (not normalised)
    double frame_rate = 0;           // frames per second
};

struct Meter {
    double period = 0;        // envelope frames per beat (fractional)
    double bpm = 0;
    double backbeat = 0;      // how clear the backbeat is (0: none; then the tempo prior chose)
    double phase = 0;         // the beats lie this fraction of a beat after the tracker's path
};

// Onset strength with its local mean (+-0.25 s) removed and negative parts
// dropped, scaled to unit RMS: what the tempo and beat stages compare.
std::vector<float> normalise_onsets(const std::vector<float>& flux, double frame_rate);

Meter estimate_meter(const OnsetSet& onsets);

// Beat positions in fractional envelope frames, from where the music starts
// to where it ends: the dynamic-programming path over the tempo-varying
// grid near `period` (tempo_path.h), moved by `phase` of a beat.
std::vector<double> track_beats(const std::vector<float>& onsets, double period, double phase, double frame_rate);

// The backbeat contrast of a beat sequence (0 below the threshold): how far
// snare onsets on beats 2 and 4 stand above those on beats 1 and 3.
double backbeat_strength(const OnsetSet& onsets, const std::vector<double>& beats);

} // namespace tribbles::audio
