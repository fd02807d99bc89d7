// The beat-tracking test set: synthesised tracks with known beats that probe
// what fools beat trackers (tempo octaves, off-beat accents, syncopation,
// swing, noise, quiet intros) across 70-180 BPM, at several sample rates.
// The unit tests and the music benchmark both run exactly this list.
#pragma once
#include <vector>

#include "audio/synth/track_synth.h"

namespace tribbles::synth {

struct TestTrack {
    TrackSpec spec;
    const char* trap; // what the track is meant to catch, for the report
};

std::vector<TestTrack> beat_test_tracks(double seconds = 30);

// Grooves drawn at random (tempo 70-180, kick, snare, hat, bass, chord and
// lead patterns from small vocabularies, swing, noise, intros, sample rates):
// a check that the analysis is not tuned to the fixed list above.
std::vector<TestTrack> random_test_tracks(int count, std::uint64_t seed, double seconds = 30);

} // namespace tribbles::synth
