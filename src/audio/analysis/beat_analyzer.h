// Beat analysis of a whole track, fed block by block while it is decoded
// (memory: the onset envelopes, ~1 KiB per second of audio): the channels
// are mixed to mono, the onset envelopes built (onset_envelope.h), and at
// the end tempo, metrical level and beats are found (beat_tracker.h) and
// given strengths (beat_track.h).
#pragma once
#include <cstdint>
#include <vector>

#include "audio/analysis/beat_track.h"
#include "audio/analysis/onset_envelope.h"

namespace tribbles::audio {

class BeatAnalyzer {
public:
    BeatAnalyzer(int sample_rate, int channels);

    void push_planar(const float* const* channels, int frames);
    void push_interleaved(const float* samples, int frames);

    std::int64_t frames() const { return frames_; }
    const OnsetEnvelope& envelope() const { return envelope_; }

    // Tempo, beats, strengths and duration of everything pushed so far.
    BeatTrack finish() const;

private:
    int sample_rate_, channels_;
    std::int64_t frames_ = 0;
    OnsetEnvelope envelope_;
    std::vector<float> mono_; // one block, reused
};

} // namespace tribbles::audio
