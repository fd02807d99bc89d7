// Decoding on a second thread while this one analyses: the reader's blocks
// are copied into a ring of fixed chunks (8 x 8192 frames: 512 KiB for
// stereo, whatever the track's length) that the
// calling thread hands to `sink` in order. The sink sees exactly the
// samples, in exactly the blocks' order, that reading the reader here
// would give (chunk edges are not block edges: the sink must not care).
// On a one-core machine, or where no thread can start, it reads here.
#pragma once
#include <functional>

namespace tribbles::audio {

class VorbisReader;

using PlanarSink = std::function<void(const float* const* channels, int frames)>;

// Returns once the reader is at its end (or stopped on an error: then
// reader.error() says which).
void decode_ahead(VorbisReader& reader, const PlanarSink& sink);
// The same without a second thread.
void decode_here(VorbisReader& reader, const PlanarSink& sink);

} // namespace tribbles::audio
