// The audio stream: the music's float samples resampled (swresample) to
// what the encoder takes (AAC: planar float at the track's rate; Opus:
// 48 kHz), cut into the encoder's frame size through a FIFO, and encoded.
// The last frame is shortened where the encoder allows it, else padded with
// silence, so the stream is as long as the samples given.
#pragma once
#include <cstdint>
#include <string>

#include "record/encoder_stream.h"

extern "C" {
struct AVAudioFifo;
struct SwrContext;
}

namespace tribbles::record {

class MediaFile;

struct AudioStreamDesc {
    const char* codec = "aac";
    int sample_rate = 44100; // of the samples given
    int channels = 2;        // 1 or 2
    int bit_rate = 160000;   // bits per second
};

class AudioStreamEncoder : private EncoderStream {
public:
    AudioStreamEncoder() : EncoderStream("audio") {}
    ~AudioStreamEncoder();

    bool open(const AudioStreamDesc& desc, MediaFile* file, std::string* error);
    // `frames` samples per channel, planar (planes[channel][i]).
    bool encode(const float* const* planes, int frames, std::string* error);
    // Resampler tail, the last (short) frame, the encoder's delayed packets.
    bool flush(std::string* error);

private:
    bool encode_fifo(bool final, std::string* error);

    SwrContext* swr_ = nullptr;
    AVAudioFifo* fifo_ = nullptr;
    AVFrame* frame_ = nullptr;
    std::int64_t next_pts_ = 0; // in samples at the encoder's rate
    std::uint8_t** converted_ = nullptr; // swr output scratch
    int converted_capacity_ = 0;
};

} // namespace tribbles::record
