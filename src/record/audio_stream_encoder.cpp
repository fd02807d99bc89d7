#include "record/audio_stream_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/audio_fifo.h>
#include <libavutil/channel_layout.h>
#include <libavutil/samplefmt.h>
#include <libswresample/swresample.h>
}

#include "record/av_error.h"

namespace tribbles::record {
namespace {

// The encoder's rate nearest to the track's (Opus only takes 48 kHz and
// its divisors; AAC takes 44.1 kHz as it is).
int pick_sample_rate(const AVCodec* codec, int wanted) {
    if (!codec->supported_samplerates) return wanted;
    int best = codec->supported_samplerates[0];
    for (const int* r = codec->supported_samplerates; *r; ++r) {
        if (*r == wanted) return wanted;
        if (*r > best) best = *r;
    }
    return best;
}

AVSampleFormat pick_sample_format(const AVCodec* codec) {
    if (!codec->sample_fmts) return AV_SAMPLE_FMT_FLTP;
    for (const AVSampleFormat* f = codec->sample_fmts; *f != AV_SAMPLE_FMT_NONE; ++f)
        if (*f == AV_SAMPLE_FMT_FLTP || *f == AV_SAMPLE_FMT_FLT) return *f;
    return codec->sample_fmts[0];
}

} // namespace

AudioStreamEncoder::~AudioStreamEncoder() {
    if (converted_) av_freep(&converted_[0]);
    av_freep(&converted_);
    av_frame_free(&frame_);
    if (fifo_) av_audio_fifo_free(fifo_);
    swr_free(&swr_);
}

bool AudioStreamEncoder::open(const AudioStreamDesc& d, MediaFile* file, std::string* error) {
    file_ = file;
    const AVCodec* codec = find_encoder(d.codec, error);
    if (!codec || !allocate(codec, &frame_, error)) return false;
    codec_->sample_fmt = pick_sample_format(codec);
    codec_->sample_rate = pick_sample_rate(codec, d.sample_rate);
    av_channel_layout_default(&codec_->ch_layout, d.channels);
    codec_->bit_rate = d.bit_rate;
    codec_->time_base = AVRational{1, codec_->sample_rate};
    codec_->thread_count = 1;
    if (!open_codec(codec, error)) return false;
    AVChannelLayout in_layout;
    av_channel_layout_default(&in_layout, d.channels);
    int code = swr_alloc_set_opts2(&swr_, &codec_->ch_layout, codec_->sample_fmt, codec_->sample_rate, &in_layout,
                                   AV_SAMPLE_FMT_FLTP, d.sample_rate, 0, nullptr);
    if (code >= 0) code = swr_init(swr_);
    if (code < 0) {
        *error = "cannot set up the audio resampler: " + av_error_text(code);
        return false;
    }
    const int frame_size = codec_->frame_size > 0 ? codec_->frame_size : 1024;
    fifo_ = av_audio_fifo_alloc(codec_->sample_fmt, d.channels, frame_size * 4);
    frame_->format = codec_->sample_fmt;
    frame_->sample_rate = codec_->sample_rate;
    av_channel_layout_copy(&frame_->ch_layout, &codec_->ch_layout);
    frame_->nb_samples = frame_size;
    if (!fifo_ || av_frame_get_buffer(frame_, 0) < 0) {
        *error = "out of memory for the audio encoder";
        return false;
    }
    return add_stream(error);
}

bool AudioStreamEncoder::encode(const float* const* planes, int frames, std::string* error) {
    // Room for what the resampler makes of these samples plus what it holds back.
    const int out_max = swr_get_out_samples(swr_, frames);
    if (out_max > converted_capacity_) {
        if (converted_) av_freep(&converted_[0]);
        av_freep(&converted_);
        if (av_samples_alloc_array_and_samples(&converted_, nullptr, codec_->ch_layout.nb_channels, out_max,
                                               codec_->sample_fmt, 0) < 0) {
            *error = "out of memory for the audio resampler";
            return false;
        }
        converted_capacity_ = out_max;
    }
    const int got = swr_convert(swr_, converted_, out_max, (const std::uint8_t**)planes, frames);
    if (got < 0 || av_audio_fifo_write(fifo_, (void**)converted_, got) < got) {
        *error = "cannot resample the music";
        return false;
    }
    return encode_fifo(false, error);
}

bool AudioStreamEncoder::encode_fifo(bool final, std::string* error) {
    const int frame_size = frame_->nb_samples;
    const bool short_last = codec_->codec->capabilities & AV_CODEC_CAP_SMALL_LAST_FRAME;
    while (av_audio_fifo_size(fifo_) >= frame_size || (final && av_audio_fifo_size(fifo_) > 0)) {
        if (av_frame_make_writable(frame_) < 0) {
            *error = "cannot reuse the audio frame";
            return false;
        }
        const int n = av_audio_fifo_read(fifo_, (void**)frame_->data, frame_size);
        if (n < frame_size) { // the last one: shorter where allowed, else silence after the music
            if (short_last) frame_->nb_samples = n;
            else av_samples_set_silence(frame_->data, n, frame_size - n, codec_->ch_layout.nb_channels,
                                        codec_->sample_fmt);
        }
        frame_->pts = next_pts_;
        next_pts_ += frame_->nb_samples;
        if (!send(frame_, error)) return false;
    }
    return true;
}

bool AudioStreamEncoder::flush(std::string* error) {
    const int tail = swr_get_out_samples(swr_, 0);
    if (tail > 0) {
        if (!encode(nullptr, 0, error)) return false; // swr_convert(NULL input) drains the resampler
    }
    if (!encode_fifo(true, error)) return false;
    return send(nullptr, error);
}

} // namespace tribbles::record
