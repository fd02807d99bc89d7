#include "record/video_recorder.h"

#include <cmath>

#include "record/av_error.h"

namespace tribbles::record {

bool VideoRecorder::open(const VideoRecorderDesc& desc, std::string* warning, std::string* error) {
    desc_ = desc;
    quiet_ffmpeg_log();
    const ContainerSpec& spec = container_spec(desc.container);
    if (!file_.create(desc.path, spec.muxer, error)) return false;
    VideoStreamDesc vd;
    vd.codec = spec.video_codec;
    vd.frames = desc.frames;
    vd.crf = desc.container == Container::Webm ? 32 : 20; // about the same look (VP9's scale runs to 63)
    return video_.open(vd, &file_, error) && open_audio(warning, error);
}

bool VideoRecorder::open_audio(std::string* warning, std::string* error) {
    if (desc_.music.path.empty()) return true;
    std::string why;
    if (!music_.open(desc_.music, &why)) {
        *warning = "the video has no sound: " + why;
        return true;
    }
    AudioStreamDesc ad;
    ad.codec = container_spec(desc_.container).audio_codec;
    ad.sample_rate = music_.sample_rate();
    ad.channels = music_.channels();
    audio_ = std::make_unique<AudioStreamEncoder>();
    return audio_->open(ad, &file_, error);
}

bool VideoRecorder::audio_up_to(std::int64_t video_frames, std::string* error) {
    if (!audio_) return true;
    // Samples are counted from the start, so rounding never accumulates.
    const std::int64_t target = std::llround(double(video_frames) / desc_.frames.fps * music_.sample_rate());
    constexpr int kChunk = 4096;
    while (audio_samples_ < target) {
        const int n = int(std::min<std::int64_t>(kChunk, target - audio_samples_));
        if (!music_.read(n, error) || !audio_->encode(music_.planes(), n, error)) return false;
        audio_samples_ += n;
    }
    return true;
}

bool VideoRecorder::add_frame(const Image& frame, std::int64_t index, std::string* error) {
    if (index < next_index_) return true; // two frames in one slot of a real-time clock: keep the first
    // The file appears with its first frame: a run stopped before that
    // leaves none (a video of no frames plays nowhere).
    if (!file_.begun() && !file_.begin(error)) return false;
    if (!video_.encode(frame, index, error)) return false;
    next_index_ = index + 1;
    return audio_up_to(next_index_, error);
}

bool VideoRecorder::finish(std::string* error) {
    if (!file_.begun()) return file_.finish(error); // no frame: no file
    const bool ok = video_.flush(error) && (!audio_ || audio_->flush(error));
    if (!ok) {
        file_.discard();
        return false;
    }
    return file_.finish(error);
}

std::unique_ptr<VideoSink> open_video_sink(const VideoRecorderDesc& desc, std::string* warning, std::string* error) {
    auto video = std::make_unique<VideoRecorder>();
    if (!video->open(desc, warning, error)) return nullptr;
    return video;
}

} // namespace tribbles::record
