// Encodes PCM to Ogg Vorbis with libvorbisenc (VBR), block by block: memory
// stays bounded for any length. A fixed stream serial keeps the output
// byte-for-byte reproducible.
#pragma once
#include <cstdio>
#include <memory>
#include <string>

#include "audio/synth/track_synth.h"

namespace tribbles::tools {

// A streaming encoder: open, write blocks of planar samples, finish.
class OggWriter {
public:
    OggWriter();
    ~OggWriter();

    bool open(const std::string& path, int sample_rate, int channels, float quality, const std::string& title,
              const std::string& artist, std::string* error);
    // channels() arrays of `frames` samples each.
    bool write(const float* const* planar, int frames);
    bool finish(std::string* error); // flushes and closes; the writer can be opened again

private:
    bool drain(bool flush);
    struct State;
    std::unique_ptr<State> s_; // also what makes the writer non-copyable
    std::string path_;
};

bool encode_ogg(synth::TrackSynth& synth, const std::string& path, float quality, const std::string& title,
                std::string* error);

} // namespace tribbles::tools
