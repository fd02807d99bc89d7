// FFmpeg's Vorbis decoder (libavcodec), fed the packets of the checked file
// one by one: no libavformat, so nothing probes the file or reads anything
// but the pages the guard passed.
#include <algorithm>
#include <vector>

#include "audio/decode/vorbis_decoder.h"
#include "audio/ogg/ogg_guard.h"
#include "audio/ogg/ogg_packet_reader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/mem.h>
}

namespace tribbles::audio {
namespace {

std::string av_message(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

// The three header packets as FFmpeg takes them: Xiph lacing (a count of 2,
// the first two lengths in 255s and a remainder, then the packets).
std::vector<std::uint8_t> xiph_laced(const std::vector<std::uint8_t> (&headers)[3]) {
    std::vector<std::uint8_t> out{2};
    for (int i = 0; i < 2; ++i) {
        std::size_t n = headers[i].size();
        for (; n >= 255; n -= 255) out.push_back(255);
        out.push_back(std::uint8_t(n));
    }
    for (const auto& h : headers) out.insert(out.end(), h.begin(), h.end());
    return out;
}

class AvVorbisDecoder final : public VorbisDecoder {
public:
    AvVorbisDecoder(std::FILE* file, const OggFileInfo& info, const std::string& path)
        : file_(file), packets_(file, info, path), path_(path), channels_(info.stream.channels),
          last_frame_(info.last_granule) {}
    ~AvVorbisDecoder() override {
        av_packet_free(&packet_);
        av_frame_free(&frame_);
        avcodec_free_context(&codec_);
        std::fclose(file_);
    }

    bool open(std::string* error);
    int next_block(float*** channels) override;
    bool restart() override;
    bool decode_segments(int index, int count, int packets) override;
    int segment() const override { return segment_; }
    const char* name() const override { return "libavcodec"; }

private:
    bool skip_headers();
    int take(std::int64_t index, const std::uint8_t* data, std::size_t size);
    int damaged(int code) { // 0 for next_block
        if (error_.empty()) error_ = path_ + ": damaged audio data (libavcodec: " + av_message(code) + ")";
        return 0;
    }

    std::FILE* file_;
    OggPacketReader packets_;
    std::string path_;
    int channels_;
    std::int64_t last_frame_; // the end page's granule: frames in the track
    std::int64_t frames_ = 0; // frames given out
    AVCodecContext* codec_ = nullptr;
    AVFrame* frame_ = nullptr;
    AVPacket* packet_ = nullptr; // points into the packet reader's bytes
    std::vector<float*> planes_;
    bool drained_ = false;
    // By segments (segment_packets_ > 0): which, the audio packets read so
    // far, the segment of the packets sent, the last packet skipped.
    int share_index_ = 0, share_count_ = 1, segment_packets_ = 0;
    std::int64_t audio_packets_ = 0;
    int segment_ = 0;
    std::vector<std::uint8_t> skipped_;
};

bool AvVorbisDecoder::open(std::string* error) {
    // Its diagnostics would add lines to the one a damaged file gets.
    av_log_set_level(AV_LOG_FATAL);
    std::vector<std::uint8_t> headers[3];
    for (auto& h : headers) {
        const std::uint8_t* data = nullptr;
        std::size_t size = 0;
        if (!packets_.next(&data, &size)) {
            *error = packets_.error().empty() ? path_ + ": is truncated: its Vorbis headers are incomplete" : packets_.error();
            return false;
        }
        h.assign(data, data + size);
    }
    const std::vector<std::uint8_t> extradata = xiph_laced(headers);
    const AVCodec* vorbis = avcodec_find_decoder(AV_CODEC_ID_VORBIS);
    codec_ = vorbis ? avcodec_alloc_context3(vorbis) : nullptr;
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!codec_ || !frame_ || !packet_) {
        *error = path_ + ": FFmpeg has no Vorbis decoder";
        return false;
    }
    codec_->extradata = static_cast<std::uint8_t*>(av_mallocz(extradata.size() + AV_INPUT_BUFFER_PADDING_SIZE));
    if (!codec_->extradata) {
        *error = path_ + ": out of memory";
        return false;
    }
    std::copy(extradata.begin(), extradata.end(), codec_->extradata);
    codec_->extradata_size = int(extradata.size());
    codec_->thread_count = 1;
    const int code = avcodec_open2(codec_, vorbis, nullptr);
    if (code < 0 || codec_->sample_fmt != AV_SAMPLE_FMT_FLTP || codec_->ch_layout.nb_channels != channels_) {
        *error = path_ + ": the Vorbis decoder refused it (libavcodec: " + (code < 0 ? av_message(code) : "unexpected format") + ")";
        return false;
    }
    planes_.resize(std::size_t(channels_));
    return true;
}

int AvVorbisDecoder::next_block(float*** channels) {
    for (;;) {
        const int got = avcodec_receive_frame(codec_, frame_);
        if (got == 0) {
            // The last block stops at the end page's granule position.
            std::int64_t n = frame_->nb_samples;
            if (last_frame_ >= 0 && segment_packets_ == 0) n = std::min(n, last_frame_ - frames_);
            if (n <= 0) continue;
            for (int c = 0; c < channels_; ++c) planes_[std::size_t(c)] = reinterpret_cast<float*>(frame_->extended_data[c]);
            *channels = planes_.data();
            frames_ += n;
            return int(n);
        }
        if (got == AVERROR_EOF) return 0;
        if (got != AVERROR(EAGAIN)) return damaged(got);
        if (drained_) return 0;
        const std::uint8_t* data = nullptr;
        std::size_t size = 0;
        if (packets_.next(&data, &size)) {
            const std::int64_t index = audio_packets_++;
            if (size == 0) continue; // an empty packet holds no audio (and would mean the end to FFmpeg)
            if (segment_packets_ > 0) {
                const int taken = take(index, data, size);
                if (taken < 0) return 0;
                if (taken == 0) continue;
            }
            packet_->data = const_cast<std::uint8_t*>(data); // not owned: copied, padded, by avcodec_send_packet
            packet_->size = int(size);
        } else if (!packets_.error().empty()) {
            error_ = packets_.error();
            return 0;
        } else {
            drained_ = true;
        }
        const int sent = avcodec_send_packet(codec_, drained_ ? nullptr : packet_);
        if (sent < 0 && sent != AVERROR_EOF) return damaged(sent);
    }
}

// By segments: 1 to send the packet, 0 to skip it, -1 on an error. The
// first packet of each of our segments after others' is preceded by the
// last packet skipped, decoded after a flush only for its overlap (FFmpeg
// gives no samples for the first packet after a flush; any are dropped).
int AvVorbisDecoder::take(std::int64_t index, const std::uint8_t* data, std::size_t size) {
    const int segment = int(index / segment_packets_);
    if (segment % share_count_ != share_index_) {
        skipped_.assign(data, data + size);
        return 0;
    }
    if (segment != segment_ && !skipped_.empty()) {
        avcodec_flush_buffers(codec_);
        packet_->data = skipped_.data();
        packet_->size = int(skipped_.size());
        const int sent = avcodec_send_packet(codec_, packet_);
        if (sent < 0) {
            damaged(sent);
            return -1;
        }
        while (avcodec_receive_frame(codec_, frame_) == 0) {
        }
        skipped_.clear();
    }
    segment_ = segment;
    return 1;
}

bool AvVorbisDecoder::decode_segments(int index, int count, int packets) {
    if (count < 1 || index < 0 || index >= count || packets < 1) return false;
    share_index_ = index;
    share_count_ = count;
    segment_packets_ = packets;
    segment_ = -1; // none yet
    return true;
}

bool AvVorbisDecoder::skip_headers() {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    for (int i = 0; i < 3; ++i)
        if (!packets_.next(&data, &size)) return false;
    return true;
}

bool AvVorbisDecoder::restart() {
    avcodec_flush_buffers(codec_);
    frames_ = 0;
    drained_ = false;
    segment_packets_ = 0;
    share_index_ = segment_ = 0;
    share_count_ = 1;
    audio_packets_ = 0;
    skipped_.clear();
    error_.clear();
    return packets_.rewind() && skip_headers();
}

} // namespace

std::unique_ptr<VorbisDecoder> open_av_vorbis_decoder(std::FILE* file, const OggFileInfo& info, const std::string& path,
                                                      std::string* error) {
    auto decoder = std::make_unique<AvVorbisDecoder>(file, info, path);
    if (!decoder->open(error)) return nullptr;
    return decoder;
}

} // namespace tribbles::audio
