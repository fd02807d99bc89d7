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

} // namespace tribbles::synth
