// What the audio and video stream encoders do alike: find an FFmpeg encoder
// by name, allocate its context and a packet, open it bit-exactly (headers
// out of band where the file wants them), add its stream to the file, and
// send it frames. Each encoder derives from it and adds its own conversion.
#pragma once
#include <string>

extern "C" {
struct AVCodec;
struct AVCodecContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
}

namespace tribbles::record {

class MediaFile;

class EncoderStream {
public:
    EncoderStream(const EncoderStream&) = delete;
    EncoderStream& operator=(const EncoderStream&) = delete;

protected:
    // `kind` ("audio", "video") names the stream in messages.
    explicit EncoderStream(const char* kind) : kind_(kind) {}
    ~EncoderStream(); // frees the packet and the context

    // The encoder called `name`; nullptr with one line in *error without it.
    static const AVCodec* find_encoder(const char* name, std::string* error);
    // The context, the packet and *frame; false (out of memory) without any.
    bool allocate(const AVCodec* codec, AVFrame** frame, std::string* error);
    // Opens the context, set up by the caller, for writing into file_.
    bool open_codec(const AVCodec* codec, std::string* error);
    // The open encoder's stream in file_.
    bool add_stream(std::string* error);
    // Gives the encoder `frame` (nullptr: drain it) and writes what is ready.
    bool send(AVFrame* frame, std::string* error);

    MediaFile* file_ = nullptr;
    AVStream* stream_ = nullptr;
    AVCodecContext* codec_ = nullptr;
    AVPacket* packet_ = nullptr;

private:
    const char* kind_;
};

} // namespace tribbles::record
