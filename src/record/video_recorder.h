// A video file of the demo: frames encoded as they are rendered, the music
// muxed beside them in sync. The video clock is the frame numbers (frame n
// is shown at n / fps); after each frame the audio is filled up to the
// video's end, so the two streams stay interleaved and a run stopped at any
// frame (Esc, SIGTERM) ends with both streams the same length.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/image.h"
#include "record/audio_stream_encoder.h"
#include "record/audio_track_source.h"
#include "record/media_file.h"
#include "record/record_target.h"
#include "record/video_sink.h"
#include "record/video_stream_encoder.h"

namespace tribbles::record {

class VideoRecorder final : public VideoSink {
public:
    // Sets up the muxer and the encoders (the file itself is written from
    // the first frame on). A music track that cannot be read is no error:
    // *warning says so and the video is silent.
    bool open(const VideoRecorderDesc& desc, std::string* warning, std::string* error);
    // Frame number `index` (indices must grow; gaps show the previous frame longer).
    bool add_frame(const Image& frame, std::int64_t index, std::string* error) override;
    // Flushes both encoders and writes the trailer: the file is playable.
    // On failure the half-written file is removed.
    bool finish(std::string* error) override;
    bool has_frames() const override { return next_index_ > 0; }

    // Before the first frame: the music starts `seconds` later into the
    // track (a window's first frame came that long after open()).
    bool skip_music(double seconds, std::string* error) override { return !audio_ || music_.skip(seconds, error); }

    bool has_audio() const { return audio_ != nullptr; }
    const char* video_codec() const override { return container_spec(desc_.container).video_codec; }
    const char* audio_codec() const override { return has_audio() ? container_spec(desc_.container).audio_codec : nullptr; }

private:
    bool open_audio(std::string* warning, std::string* error);
    bool audio_up_to(std::int64_t video_frames, std::string* error); // the music until frame `video_frames` begins

    VideoRecorderDesc desc_;
    MediaFile file_;
    VideoStreamEncoder video_;
    std::unique_ptr<AudioStreamEncoder> audio_;
    AudioTrackSource music_;
    std::int64_t next_index_ = 0;     // one past the last frame encoded
    std::int64_t audio_samples_ = 0;  // track samples encoded so far
};

} // namespace tribbles::record
