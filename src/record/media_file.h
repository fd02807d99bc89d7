// One output file through libavformat: the muxer the container names, its
// streams, packets written interleaved, and the trailer that makes the file
// playable (an MP4 without its index at the end plays nowhere). Muxed
// bit-exactly (no creation time, no random Matroska IDs), so two identical
// runs give identical files.
#pragma once
#include <string>

extern "C" {
struct AVFormatContext;
struct AVFrame;
struct AVStream;
struct AVCodecContext;
struct AVPacket;
}

namespace tribbles::record {

class MediaFile {
public:
    MediaFile() = default;
    ~MediaFile(); // an unfinished file is closed and removed
    MediaFile(const MediaFile&) = delete;
    MediaFile& operator=(const MediaFile&) = delete;

    // Prepares the muxer; nothing is written yet. False with one line in *error.
    bool create(const std::string& path, const char* muxer, std::string* error);
    // Encoders must put their headers out of band (AV_CODEC_FLAG_GLOBAL_HEADER).
    bool wants_global_header() const;
    // A stream for an opened encoder; nullptr (and *error) on failure.
    AVStream* add_stream(const AVCodecContext* encoder, std::string* error);
    // Opens the file and writes the header, once every stream is added.
    bool begin(std::string* error);
    bool begun() const { return opened_; }
    // Takes the packet (timestamps in the encoder's time base) and unrefs it.
    bool write(AVPacket* packet, const AVCodecContext* encoder, AVStream* stream, std::string* error);
    // Gives `frame` to the encoder (nullptr: end of stream, drain it) and
    // writes every packet it has ready; `what` names it in messages.
    bool encode(AVCodecContext* encoder, AVFrame* frame, AVStream* stream, AVPacket* scratch, const char* what,
                std::string* error);
    // Writes the trailer and closes the file: playable from here on. Not
    // begun (no frame came): nothing was written and nothing is.
    bool finish(std::string* error);
    // Closes and deletes a file that failed halfway.
    void discard();

    const std::string& path() const { return path_; }

private:
    bool fail(const std::string& what, int code, std::string* error) const;

    AVFormatContext* context_ = nullptr;
    std::string path_;
    bool opened_ = false;
};

} // namespace tribbles::record
