#include "record/video_stream_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "record/av_error.h"

namespace tribbles::record {
namespace {

// The encoders' own knobs. x264 "medium" and VP9 "good, cpu-used 4" are
// their usual speed/size middles; VP9's crf needs b=0 to mean quality.
void set_codec_options(AVCodecContext* c, const VideoStreamDesc& d) {
    const std::string crf = std::to_string(d.crf);
    if (std::string(d.codec) == "libx264") {
        av_opt_set(c->priv_data, "preset", "medium", 0);
        av_opt_set(c->priv_data, "crf", crf.c_str(), 0);
    } else {
        c->bit_rate = 0;
        av_opt_set(c->priv_data, "deadline", "good", 0);
        av_opt_set(c->priv_data, "cpu-used", "4", 0);
        av_opt_set(c->priv_data, "crf", crf.c_str(), 0);
        av_opt_set(c->priv_data, "row-mt", "0", 0);
    }
}

} // namespace

VideoStreamEncoder::~VideoStreamEncoder() {
    sws_freeContext(sws_);
    av_frame_free(&yuv_);
}

int VideoStreamEncoder::width() const { return codec_ ? codec_->width : 0; }
int VideoStreamEncoder::height() const { return codec_ ? codec_->height : 0; }

bool VideoStreamEncoder::open(const VideoStreamDesc& d, MediaFile* file, std::string* error) {
    file_ = file;
    const AVCodec* codec = find_encoder(d.codec, error);
    if (!codec) return false;
    const int width = d.frames.width & ~1, height = d.frames.height & ~1;
    if (width < 2 || height < 2) {
        *error = "a video needs a frame of at least 2x2 pixels";
        return false;
    }
    if (!allocate(codec, &yuv_, error)) return false;
    codec_->width = width;
    codec_->height = height;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->framerate = av_d2q(d.frames.fps, 100000);
    codec_->time_base = av_inv_q(codec_->framerate);
    codec_->gop_size = int(d.frames.fps * 2 + 0.5); // a key frame every 2 s: players can seek
    codec_->thread_count = 1;                // output identical on every machine
    codec_->color_range = AVCOL_RANGE_MPEG;
    codec_->colorspace = AVCOL_SPC_BT709;
    codec_->color_primaries = AVCOL_PRI_BT709;
    codec_->color_trc = AVCOL_TRC_BT709;
    set_codec_options(codec_, d);
    if (!open_codec(codec, error)) return false;
    yuv_->format = codec_->pix_fmt;
    yuv_->width = width;
    yuv_->height = height;
    if (const int code = av_frame_get_buffer(yuv_, 0); code < 0) {
        *error = "cannot allocate a video frame: " + av_error_text(code);
        return false;
    }
    return add_stream(error);
}

bool VideoStreamEncoder::convert(const Image& frame, std::string* error) {
    // The stream's own size (an odd frame minus its last column / row) is
    // a crop; any other size (the window was resized) is scaled.
    const bool crop = (frame.width & ~1) == codec_->width && (frame.height & ~1) == codec_->height;
    const int src_w = crop ? codec_->width : frame.width, src_h = crop ? codec_->height : frame.height;
    if (!sws_ || src_w != source_width_ || src_h != source_height_) {
        sws_freeContext(sws_);
        sws_ = sws_getContext(src_w, src_h, AV_PIX_FMT_RGBA, codec_->width, codec_->height, codec_->pix_fmt,
                              SWS_BILINEAR | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
        if (!sws_) {
            *error = "cannot convert RGBA frames to YUV";
            return false;
        }
        // Full-range RGB in, BT.709 limited-range YUV out (what the stream is tagged as).
        const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
        sws_setColorspaceDetails(sws_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
        source_width_ = src_w;
        source_height_ = src_h;
    }
    const int code = av_frame_make_writable(yuv_);
    if (code < 0) {
        *error = "cannot reuse the video frame: " + av_error_text(code);
        return false;
    }
    const std::uint8_t* src[1] = {frame.rgba.data()};
    const int stride[1] = {frame.width * 4};
    sws_scale(sws_, src, stride, 0, src_h, yuv_->data, yuv_->linesize);
    return true;
}

bool VideoStreamEncoder::encode(const Image& frame, std::int64_t index, std::string* error) {
    if (!convert(frame, error)) return false;
    yuv_->pts = index;
    return send(yuv_, error);
}

bool VideoStreamEncoder::flush(std::string* error) { return send(nullptr, error); }

} // namespace tribbles::record
