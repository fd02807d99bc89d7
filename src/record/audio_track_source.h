// The music as the video hears it: the track decoded by the project's
// Vorbis reader (a second reader, apart from the one playing on the device),
// from a start position, looping like the demo's music or silent after the
// end, handed out in exactly the number of samples asked for, so the audio
// stream ends where the video does.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "audio/vorbis_reader.h"

namespace tribbles::record {

struct MusicClip {
    std::string path;     // empty: no music (a video without sound)
    double start_s = 0;   // track position of the first video frame
    bool loop = true;     // as music.loop: wrap at the end, else silence
};

class AudioTrackSource {
public:
    // Opens the track and skips to clip.start_s. False with one line in *error.
    bool open(const MusicClip& clip, std::string* error);

    int sample_rate() const { return reader_.sample_rate(); }
    int channels() const { return channels_; } // the track's, capped at 2 (stereo mixdown)

    // Moves on by `seconds` of music without handing it out.
    bool skip(double seconds, std::string* error);
    // Fills planes[c][0..frames) for each of channels(); past a non-looping
    // end, with silence. Returns false only when the data is damaged.
    bool read(int frames, std::string* error);
    const float* const* planes() const { return plane_ptrs_; }

private:
    bool refill(std::string* error); // next decoded block into block_

    audio::VorbisReader reader_;
    bool loop_ = true, ended_ = false;
    int channels_ = 2;
    // The decoder's current block (valid until its next read) and how far
    // into it we are.
    float** block_ = nullptr;
    int block_frames_ = 0, block_used_ = 0;
    std::vector<float> out_[2];
    const float* plane_ptrs_[2] = {nullptr, nullptr};
};

} // namespace tribbles::record
