#include "record/recorder.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/summary_stats.h"

namespace tribbles::record {
namespace {

double now_ms() {
    using Clock = std::chrono::steady_clock;
    return std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count();
}

} // namespace

Recorder::~Recorder() {
    std::string error;
    if (active_ && !stop(&error)) std::fprintf(stderr, "tribbles: %s\n", error.c_str());
}

bool Recorder::start(const RecordDesc& desc, double now, std::string* error) {
    desc_ = desc;
    frames_ = 0;
    start_seconds_ = now;
    const RecordTarget target = classify_record_target(desc.target, desc.target_is_folder);
    if (target.kind == RecordTarget::Kind::Unknown) {
        *error = unknown_container_message(target);
        return false;
    }
    is_video_ = target.kind == RecordTarget::Kind::Video;
    if (is_video_) {
        std::string warning;
        video_ = open_video_sink({desc.target, target.container, desc.frames, desc.music}, &warning, error);
        if (!video_) return false;
        if (!warning.empty()) std::fprintf(stderr, "tribbles: %s\n", warning.c_str());
        else if (desc.music.path.empty())
            std::fprintf(stderr, "tribbles: %s has no sound (%s)\n", desc.target.c_str(), desc.silent_reason.c_str());
        video_codec_ = video_->video_codec();
        audio_codec_ = video_->audio_codec() ? video_->audio_codec() : "";
    } else {
        png_.open(desc.target);
    }
    active_ = true;
    ++recordings_;
    progress_.begin(desc.target, desc.total_frames, now);
    return true;
}

bool Recorder::add_frame(const Image& frame, double now, std::string* error) {
    const double t0 = now_ms();
    bool ok = true;
    if (is_video_) {
        // A window's first frame is the video's start: the music moves on
        // by the time that frame took to come, so it stays in sync.
        if (desc_.real_time && frames_ == 0) {
            ok = video_->skip_music(now - start_seconds_, error);
            start_seconds_ = now;
        }
        const std::int64_t slot = desc_.real_time ? std::llround((now - start_seconds_) * desc_.frames.fps)
                                                  : std::int64_t(frames_);
        ok = ok && video_->add_frame(frame, slot, error);
    } else {
        ok = png_.add_frame(frame, frames_, error);
    }
    if (!ok) {
        progress_.end();
        video_.reset(); // removes the half-written file
        active_ = false;
        return false;
    }
    add_ms_.push_back(now_ms() - t0);
    ++frames_;
    ++frames_total_;
    progress_.frame_done(frames_, now);
    return true;
}

bool Recorder::stop(std::string* error) {
    if (!active_) return true;
    active_ = false;
    progress_.end();
    if (!video_) return true;
    if (!video_->has_frames())
        std::fprintf(stderr, "tribbles: no frame was recorded, so there is no %s\n", desc_.target.c_str());
    const double t0 = now_ms();
    const bool ok = video_->finish(error);
    finish_ms_ += now_ms() - t0;
    video_.reset();
    return ok;
}

void Recorder::write_stats(JsonWriter& j) const {
    if (recordings_ == 0) {
        j.value("recordings", 0);
        return;
    }
    const Summary ms = summarize(add_ms_);
    j.value("path", desc_.target)
        .value("kind", is_video_ ? "video" : "png")
        .value("recordings", (long long)recordings_)
        .value("frames", (long long)frames_total_);
    if (is_video_) j.value("video_codec", video_codec_);
    if (is_video_ && !audio_codec_.empty()) j.value("audio_codec", audio_codec_);
    else j.null("audio_codec");
    j.begin_object("encode_ms").value("median", ms.median).value("p95", ms.p95).value("mean", ms.mean).end_object();
    j.value("finish_ms", finish_ms_); // the encoders' delayed frames and the trailer
    // What a frame really costs: x264 holds ~40 frames back (lookahead) and
    // encodes them at the end, so the per-call times alone understate it.
    j.value("ms_per_frame", frames_total_ ? (ms.mean * double(add_ms_.size()) + finish_ms_) / double(frames_total_) : 0.0);
}

} // namespace tribbles::record
