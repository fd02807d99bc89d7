#include "record/audio_track_source.h"

#include <algorithm>
#include <cmath>

namespace tribbles::record {

bool AudioTrackSource::open(const MusicClip& clip, std::string* error) {
    if (!reader_.open(clip.path, error)) return false;
    loop_ = clip.loop;
    channels_ = std::min(reader_.channels(), 2);
    return skip(clip.start_s, error);
}

bool AudioTrackSource::skip(double seconds, std::string* error) {
    // By decoding: the reader streams, and decoding is a few ms per minute.
    std::int64_t left = std::llround(std::max(0.0, seconds) * reader_.sample_rate());
    while (left > 0 && !ended_) {
        if (block_used_ == block_frames_) {
            if (!refill(error)) return false;
            continue;
        }
        const int n = int(std::min<std::int64_t>(left, block_frames_ - block_used_));
        block_used_ += n;
        left -= n;
    }
    return true;
}

bool AudioTrackSource::refill(std::string* error) {
    block_used_ = 0;
    block_frames_ = ended_ ? 0 : reader_.read_planar(&block_);
    if (block_frames_ > 0) return true;
    if (!reader_.error().empty()) {
        *error = reader_.error();
        return false;
    }
    // The end of the track: around again (looping), else silence from here.
    if (loop_ && reader_.rewind()) block_frames_ = reader_.read_planar(&block_);
    if (block_frames_ <= 0) {
        ended_ = true;
        block_frames_ = 0;
    }
    return true;
}

bool AudioTrackSource::read(int frames, std::string* error) {
    for (int c = 0; c < channels_; ++c) {
        out_[c].assign(std::size_t(frames), 0.0f);
        plane_ptrs_[c] = out_[c].data();
    }
    int done = 0;
    while (done < frames && !ended_) {
        if (block_used_ == block_frames_) {
            if (!refill(error)) return false;
            continue;
        }
        const int n = std::min(frames - done, block_frames_ - block_used_);
        // A file with more than two channels keeps its first two.
        for (int c = 0; c < channels_; ++c)
            std::copy_n(block_[c] + block_used_, n, out_[c].begin() + done);
        block_used_ += n;
        done += n;
    }
    return true;
}

} // namespace tribbles::record
