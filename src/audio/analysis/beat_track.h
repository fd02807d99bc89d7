// What beat analysis yields for one track: tempo, beat times with a strength
// each, and the beat energy: a continuous curve in 0..1 that rises over the
// last 40 ms before each beat (a raised cosine) to the beat's strength and
// decays exponentially after it. It is evaluated from the beat list (binary
// search, two exponentials), so it costs nothing to store and is exact at
// any time, however the demo's clock steps.
#pragma once
#include <vector>

namespace tribbles::audio {

struct BeatTrack {
    double duration_s = 0;
    double bpm = 0;
    double backbeat = 0;          // clarity of the backbeat that set level and phase (0: the tempo prior did)
    std::vector<double> beats;    // seconds, ascending
    std::vector<float> strength;  // one per beat, 0..1: loudness and accent
    double decay_s = 0.1;         // time constant of the energy's fall after a beat

    // Beat energy at `seconds` into the track: 0..1, peaks of `strength`
    // exactly on the beats.
    float energy(double seconds) const;
    // Strength of the latest beat at or before `seconds` (0 before the first):
    // what "a strong beat just happened" means for harder jumps.
    float last_beat_strength(double seconds) const;

    // The attack and the decay as fractions of the beat period.
    static constexpr double kAttackSeconds = 0.04;
    static constexpr double kDecayOfPeriod = 0.25;
};

} // namespace tribbles::audio
