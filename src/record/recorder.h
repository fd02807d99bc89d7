// What the app holds to record: `--record` from the first frame, or F9 in a
// window. Picks the PNG folder or the video file from the target, gives
// each frame its slot on the video clock, shows the progress line and keeps
// the figures of the --stats "record" section.
//
// Video clock: headless, frame k of the run is slot k (the virtual clock
// advances 1/fps per frame, so picture and music agree exactly). In a window
// frames come when they are drawn: a frame goes to the slot of its wall-clock
// time since the start, at --fps; a slot already taken drops the frame, an
// empty one shows the previous frame longer.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/json_writer.h"
#include "record/frame_format.h"
#include "record/png_sequence.h"
#include "record/record_progress.h"
#include "record/video_sink.h"

namespace tribbles::record {

struct RecordDesc {
    std::string target;       // a folder (PNG per frame) or FILE.mp4 / .mkv / .webm
    bool target_is_folder = false;
    FrameFormat frames;        // of the frames to come
    std::optional<std::uint64_t> total_frames; // for the progress line
    bool real_time = false;    // window: slots from the wall clock
    MusicClip music;           // path empty: a silent video, for silent_reason
    std::string silent_reason; // "--no-music", ...
};

class Recorder {
public:
    Recorder() = default;
    ~Recorder(); // a video still recording is finished, so it stays playable
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // False with one line in *error (nothing is left behind then).
    bool start(const RecordDesc& desc, double now_seconds, std::string* error);
    bool active() const { return active_; }
    const std::string& path() const { return desc_.target; }
    // The frame just rendered (top row first) at `now_seconds` (real time).
    bool add_frame(const Image& frame, double now_seconds, std::string* error);
    // Finishes the file (the video's trailer); false when that write failed.
    bool stop(std::string* error);

    // The --stats "record" section.
    void write_stats(JsonWriter& j) const;

private:
    RecordDesc desc_;
    bool active_ = false, is_video_ = false;
    PngSequence png_;
    std::unique_ptr<VideoSink> video_;
    RecordProgress progress_;
    double start_seconds_ = 0;
    std::uint64_t frames_ = 0; // added since start
    // Over the run, for --stats.
    std::uint64_t recordings_ = 0, frames_total_ = 0;
    std::vector<double> add_ms_; // per frame: conversion, encoding, muxing (or PNG writing)
    double finish_ms_ = 0;       // flushing the encoders, the trailer
    std::string video_codec_, audio_codec_;
};

} // namespace tribbles::record
