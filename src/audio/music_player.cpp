#include "audio/music_player.h"

#include <algorithm>
#include <cmath>

#include <AL/al.h>
#include <AL/alext.h>

namespace tribbles::audio {
namespace {

LPALGETSOURCEDVSOFT get_source_dv = nullptr;

} // namespace

bool MusicPlayer::start(VorbisReader* reader, const AudioDevice* device, const MusicPlayerDesc& desc, std::string* error) {
    stop();
    reader_ = reader;
    device_ = device;
    desc_ = desc;
    desc_.buffers = std::clamp(desc_.buffers, 2, kMaxBuffers);
    desc_.buffer_ms = std::clamp(desc_.buffer_ms, 5, 1000);
    out_channels_ = reader->channels() >= 2 ? 2 : 1;
    format_ = out_channels_ == 2 ? AL_FORMAT_STEREO16 : AL_FORMAT_MONO16;
    if (device->has_latency)
        get_source_dv = reinterpret_cast<LPALGETSOURCEDVSOFT>(alGetProcAddress("alGetSourcedvSOFT"));
    const int buffer_frames = std::max(64, reader->sample_rate() * desc_.buffer_ms / 1000);
    pcm_.assign(std::size_t(buffer_frames * out_channels_), 0);
    if (!reader->rewind()) {
        *error = "cannot rewind the track";
        return false;
    }
    alGetError();
    alGenSources(1, &source_);
    buffers_.resize(std::size_t(desc_.buffers));
    alGenBuffers(desc_.buffers, buffers_.data());
    if (alGetError() != AL_NO_ERROR) {
        *error = "OpenAL could not create a source and buffers";
        stop();
        return false;
    }
    alSourcei(source_, AL_SOURCE_RELATIVE, AL_TRUE); // music, not a sound in the room
    alSource3f(source_, AL_POSITION, 0, 0, 0);
    decoded_ = 0;
    track_frames_ = -1;
    queue_head_ = queue_count_ = 0;
    end_of_track_ = finished_ = false;
    underruns_ = 0;
    for (unsigned b : buffers_)
        if (!refill(b)) break;
    alSourcePlay(source_);
    if (alGetError() != AL_NO_ERROR || queue_count_ == 0) {
        *error = "OpenAL could not start the music";
        stop();
        return false;
    }
    return true;
}

int MusicPlayer::fill(unsigned buffer) {
    const int capacity = int(pcm_.size()) / out_channels_;
    int frames = 0;
    while (frames < capacity && !end_of_track_) {
        const int n = reader_->read_s16(pcm_.data() + std::size_t(frames * out_channels_), out_channels_, capacity - frames);
        frames += n;
        decoded_ += n;
        if (n > 0) continue;
        if (!reader_->error().empty() || !desc_.loop || (track_frames_ < 0 && decoded_ == 0)) {
            end_of_track_ = true;
        } else {
            if (track_frames_ < 0) track_frames_ = decoded_; // the track's length, learnt at its first end
            if (!reader_->rewind()) end_of_track_ = true;
        }
    }
    if (frames > 0)
        alBufferData(buffer, format_, pcm_.data(), ALsizei(frames * out_channels_ * int(sizeof(std::int16_t))),
                     reader_->sample_rate());
    return frames;
}

bool MusicPlayer::refill(unsigned buffer) {
    const std::int64_t start = decoded_;
    const int n = fill(buffer);
    if (n == 0) return false;
    alSourceQueueBuffers(source_, 1, &buffer);
    const int slot = (queue_head_ + queue_count_++) % kMaxBuffers;
    queued_start_[std::size_t(slot)] = start;
    return true;
}

void MusicPlayer::update() {
    if (!source_) return;
    ALint processed = 0;
    alGetSourcei(source_, AL_BUFFERS_PROCESSED, &processed);
    while (processed-- > 0 && queue_count_ > 0) {
        ALuint b = 0;
        alSourceUnqueueBuffers(source_, 1, &b);
        queue_head_ = (queue_head_ + 1) % kMaxBuffers;
        --queue_count_;
        if (!end_of_track_) refill(b);
    }
    ALint state = 0;
    alGetSourcei(source_, AL_SOURCE_STATE, &state);
    if (state != AL_PLAYING && queue_count_ > 0) { // the queue ran dry during a stall: go on
        alSourcePlay(source_);
        ++underruns_;
    }
    if (end_of_track_ && queue_count_ == 0) finished_ = true;
}

double MusicPlayer::heard_seconds() const {
    if (!source_ || !reader_) return 0;
    const double rate = reader_->sample_rate();
    double offset = 0;
    if (get_source_dv) {
        ALdouble v[2] = {0, 0}; // offset into the queue, device latency
        get_source_dv(source_, AL_SEC_OFFSET_LATENCY_SOFT, v);
        offset = v[0];
        latency_ = v[1];
    } else {
        ALfloat seconds = 0;
        alGetSourcef(source_, AL_SEC_OFFSET, &seconds);
        offset = seconds;
    }
    const std::int64_t head = queue_count_ > 0 ? queued_start_[std::size_t(queue_head_)] : decoded_;
    double frames = std::max(0.0, double(head) + (offset - latency_) * rate);
    if (track_frames_ > 0) frames = std::fmod(frames, double(track_frames_));
    return frames / rate;
}

void MusicPlayer::stop() {
    if (source_) {
        alSourceStop(source_);
        alSourcei(source_, AL_BUFFER, 0);
        alDeleteSources(1, &source_);
        source_ = 0;
    }
    if (!buffers_.empty()) {
        alDeleteBuffers(ALsizei(buffers_.size()), buffers_.data());
        buffers_.clear();
    }
    queue_count_ = 0;
}

} // namespace tribbles::audio
