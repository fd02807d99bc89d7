// Encodes a synthesised track to Ogg Vorbis with libvorbisenc (VBR), block
// by block: memory stays bounded for any length. A fixed stream serial keeps
// the output byte-for-byte reproducible.
#pragma once
#include <string>

#include "audio/synth/track_synth.h"

namespace tribbles::tools {

bool encode_ogg(synth::TrackSynth& synth, const std::string& path, float quality, const std::string& title,
                std::string* error);

} // namespace tribbles::tools
