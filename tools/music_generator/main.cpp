// tribbles-music-gen: renders the demo's own track (src/audio/synth/
// default_track.cpp), encodes it to Ogg Vorbis with libvorbisenc and writes
// its true beat times beside it. Deterministic: the same build writes the
// same bytes. Usage: tribbles-music-gen OUT_PREFIX  (writes OUT_PREFIX.ogg
// and OUT_PREFIX.beats.txt)
#include <cstdio>
#include <string>

#include "audio/synth/default_track.h"
#include "ogg_encoder.h"

using namespace tribbles;

// ~128 kbit/s: transparent enough for a demo, 1.2 MB for 96 s.
constexpr float kQuality = 0.4f;

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT_PREFIX   (writes OUT_PREFIX.ogg and OUT_PREFIX.beats.txt)\n", argv[0]);
        return 2;
    }
    const std::string prefix = argv[1];
    const synth::TrackSpec spec = synth::default_track();
    synth::TrackSynth synth(spec);
    std::string error;
    if (!tools::encode_ogg(synth, prefix + ".ogg", kQuality, "Tribble Groove", &error)) {
        std::fprintf(stderr, "tribbles-music-gen: %s\n", error.c_str());
        return 1;
    }
    std::FILE* beats = std::fopen((prefix + ".beats.txt").c_str(), "w");
    bool ok = beats != nullptr;
    if (beats) {
        for (double t : synth.beats()) std::fprintf(beats, "%.4f\n", t);
        ok = std::fclose(beats) == 0;
    }
    if (!ok) {
        std::fprintf(stderr, "tribbles-music-gen: cannot write %s.beats.txt\n", prefix.c_str());
        return 1;
    }
    std::printf("wrote %s.ogg (%.1f s, %zu beats at %.0f BPM) and %s.beats.txt\n", prefix.c_str(), synth.duration_s(),
                synth.beats().size(), spec.bpm, prefix.c_str());
    return 0;
}
