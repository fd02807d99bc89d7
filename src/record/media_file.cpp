#include "record/media_file.h"

#include <unistd.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "record/av_error.h"

namespace tribbles::record {

MediaFile::~MediaFile() {
    if (context_) discard();
}

bool MediaFile::fail(const std::string& what, int code, std::string* error) const {
    *error = "cannot " + what + " " + path_ + ": " + av_error_text(code);
    return false;
}

bool MediaFile::create(const std::string& path, const char* muxer, std::string* error) {
    path_ = path;
    const int code = avformat_alloc_output_context2(&context_, nullptr, muxer, path.c_str());
    if (code < 0 || !context_) return fail(std::string("set up the ") + muxer + " muxer for", code, error);
    context_->flags |= AVFMT_FLAG_BITEXACT;
    return true;
}

bool MediaFile::wants_global_header() const { return context_->oformat->flags & AVFMT_GLOBALHEADER; }

AVStream* MediaFile::add_stream(const AVCodecContext* encoder, std::string* error) {
    AVStream* stream = avformat_new_stream(context_, nullptr);
    if (!stream) {
        fail("add a stream to", AVERROR(ENOMEM), error);
        return nullptr;
    }
    const int code = avcodec_parameters_from_context(stream->codecpar, encoder);
    if (code < 0) {
        fail("describe a stream of", code, error);
        return nullptr;
    }
    stream->time_base = encoder->time_base; // a wish: the muxer may choose another
    if (encoder->codec_type == AVMEDIA_TYPE_VIDEO) stream->avg_frame_rate = encoder->framerate;
    return stream;
}

bool MediaFile::begin(std::string* error) {
    int code = avio_open(&context_->pb, path_.c_str(), AVIO_FLAG_WRITE);
    if (code < 0) return fail("write", code, error);
    opened_ = true;
    code = avformat_write_header(context_, nullptr);
    if (code < 0) return fail("write the header of", code, error);
    avio_flush(context_->pb); // on disk now: a file that is there has begun
    return true;
}

bool MediaFile::write(AVPacket* packet, const AVCodecContext* encoder, AVStream* stream, std::string* error) {
    av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int code = av_interleaved_write_frame(context_, packet); // takes the packet's data
    if (code < 0) return fail("write", code, error);
    if (context_->pb->error < 0) return fail("write", context_->pb->error, error);
    return true;
}

bool MediaFile::encode(AVCodecContext* encoder, AVFrame* frame, AVStream* stream, AVPacket* scratch,
                       const char* what, std::string* error) {
    int code = avcodec_send_frame(encoder, frame);
    if (code < 0) {
        *error = std::string("the ") + what + " encoder refused a frame: " + av_error_text(code);
        return false;
    }
    while ((code = avcodec_receive_packet(encoder, scratch)) >= 0)
        if (!write(scratch, encoder, stream, error)) return false;
    if (code != AVERROR(EAGAIN) && code != AVERROR_EOF) {
        *error = std::string("the ") + what + " encoder failed: " + av_error_text(code);
        return false;
    }
    return true;
}

bool MediaFile::finish(std::string* error) {
    if (!opened_) {
        discard();
        return true;
    }
    int code = av_write_trailer(context_);
    if (code >= 0) code = context_->pb->error;
    const int close_code = avio_closep(&context_->pb);
    opened_ = false;
    avformat_free_context(context_);
    context_ = nullptr;
    if (code < 0 || close_code < 0) {
        fail("write", code < 0 ? code : close_code, error);
        ::unlink(path_.c_str());
        return false;
    }
    return true;
}

void MediaFile::discard() {
    if (!context_) return;
    if (opened_) {
        avio_closep(&context_->pb);
        ::unlink(path_.c_str());
    }
    opened_ = false;
    avformat_free_context(context_);
    context_ = nullptr;
}

} // namespace tribbles::record
