// Planar float blocks to interleaved 16-bit frames for playback, mixed to
// 1 or 2 channels: mono is the mean of all channels; stereo takes each
// channel by its place in Vorbis's channel order (left, right, or centre,
// LFE and mono at -3 dB into both), each side scaled by its weights' sum
// so that a full-scale track stays in range.
#pragma once
#include <cstdint>

namespace tribbles::audio {

// Frames [first, first + frames) of `in` (in_channels planes, 1..8) into
// `out` (out_channels interleaved, 1 or 2).
void mix_to_s16(const float* const* in, int in_channels, int first, int frames, std::int16_t* out, int out_channels);

} // namespace tribbles::audio
