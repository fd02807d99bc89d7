// The video stream: RGBA frames from the renderer, converted to YUV 4:2:0
// (swscale, BT.709 limited range, tagged so players decode the colours the
// demo drew) and encoded at a constant frame rate (libx264 or libvpx-vp9).
// One encoder thread and bit-exact conversion: the same frames give the same
// stream on every run (libx264 and libvpx only vary with their thread count).
#pragma once
#include <cstdint>
#include <string>

#include "core/image.h"

#include "record/encoder_stream.h"
#include "record/frame_format.h"

extern "C" {
struct SwsContext;
}

namespace tribbles::record {

class MediaFile;

struct VideoStreamDesc {
    const char* codec = "libx264";
    FrameFormat frames;        // odd sizes lose their last column / row (4:2:0)
    int crf = 20;              // constant quality: lower is better and bigger (x264 and VP9 scales differ)
};

class VideoStreamEncoder : private EncoderStream {
public:
    VideoStreamEncoder() : EncoderStream("video") {}
    ~VideoStreamEncoder();

    // Opens the encoder and adds its stream to *file (before file->begin()).
    bool open(const VideoStreamDesc& desc, MediaFile* file, std::string* error);
    // Frame number `index` (its time is index / fps); indices must grow.
    // A frame of another size (a resized window) is scaled to the stream's.
    bool encode(const Image& frame, std::int64_t index, std::string* error);
    // Drains the encoder's delayed frames into the file.
    bool flush(std::string* error);

    int width() const;
    int height() const;

private:
    bool convert(const Image& frame, std::string* error);

    AVFrame* yuv_ = nullptr;
    SwsContext* sws_ = nullptr;
    int source_width_ = 0, source_height_ = 0;
};

} // namespace tribbles::record
