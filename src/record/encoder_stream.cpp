#include "record/encoder_stream.h"

extern "C" {
#include <libavcodec/avcodec.h>
}

#include "record/av_error.h"
#include "record/media_file.h"

namespace tribbles::record {

EncoderStream::~EncoderStream() {
    av_packet_free(&packet_);
    avcodec_free_context(&codec_);
}

const AVCodec* EncoderStream::find_encoder(const char* name, std::string* error) {
    const AVCodec* codec = avcodec_find_encoder_by_name(name);
    if (!codec) *error = std::string("this FFmpeg has no ") + name + " encoder";
    return codec;
}

bool EncoderStream::allocate(const AVCodec* codec, AVFrame** frame, std::string* error) {
    codec_ = avcodec_alloc_context3(codec);
    *frame = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!codec_ || !*frame || !packet_) {
        *error = std::string("out of memory for the ") + kind_ + " encoder";
        return false;
    }
    return true;
}

bool EncoderStream::open_codec(const AVCodec* codec, std::string* error) {
    codec_->flags |= AV_CODEC_FLAG_BITEXACT;
    if (file_->wants_global_header()) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    const int code = avcodec_open2(codec_, codec, nullptr);
    if (code < 0) {
        *error = std::string("cannot open the ") + codec->name + " encoder: " + av_error_text(code);
        return false;
    }
    return true;
}

bool EncoderStream::add_stream(std::string* error) {
    stream_ = file_->add_stream(codec_, error);
    return stream_ != nullptr;
}

bool EncoderStream::send(AVFrame* frame, std::string* error) {
    return file_->encode(codec_, frame, stream_, packet_, kind_, error);
}

} // namespace tribbles::record
