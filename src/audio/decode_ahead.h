// Decoding on other threads while this one analyses. Where the decoder can
// decode by segments (libavcodec, decode/vorbis_decoder.h), two threads
// each decode every other segment of kSegmentPackets packets (the second
// on its own reader of the same file, checked again); otherwise one thread
// decodes it all. Their blocks are copied into rings of fixed chunks (8 x
// 8192 frames each: 512 KiB for stereo, whatever the track's length), which
// this thread hands to `sink` segment by segment, in order. The sink sees
// exactly the samples, in exactly the order, that reading the reader here
// gives (chunk edges are not block edges: the sink must not care).
// On a one-core machine, or where no thread can start, it reads here.
#pragma once
#include <functional>
#include <string>

namespace tribbles::audio {

class VorbisReader;

using PlanarSink = std::function<void(const float* const* channels, int frames)>;

constexpr int kSegmentPackets = 32; // ~0.75 s at 44.1 kHz

// Returns once the track is at its end; false with one line in *error
// where a decoder stopped on damage (the sink then had part of the track).
// `threads` decoding threads (1 or 2), segments of `segment_packets`.
bool decode_ahead(VorbisReader& reader, const PlanarSink& sink, std::string* error, int threads = 2,
                  int segment_packets = kSegmentPackets);
// The same without other threads.
bool decode_here(VorbisReader& reader, const PlanarSink& sink, std::string* error);

} // namespace tribbles::audio
