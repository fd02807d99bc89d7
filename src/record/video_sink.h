// What the recorder needs of a video file: frames in, the music beside them,
// a trailer at the end. Built with FFmpeg (video_recorder.*) or, where the
// build was configured with -DTRIBBLES_VIDEO=OFF (the lean bundle for a lent
// GPU machine, which carries no FFmpeg), refused with one line.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "core/image.h"
#include "record/audio_track_source.h"
#include "record/frame_format.h"
#include "record/record_target.h"

namespace tribbles::record {

struct VideoRecorderDesc {
    std::string path;
    Container container = Container::Mp4;
    FrameFormat frames;        // of the frames to come
    MusicClip music;           // music.path empty: video only
};

class VideoSink {
public:
    virtual ~VideoSink() = default;
    // Frame number `index` (indices must grow; gaps show the previous frame longer).
    virtual bool add_frame(const Image& frame, std::int64_t index, std::string* error) = 0;
    // Flushes the encoders and writes the trailer: the file is playable.
    // On failure the half-written file is removed.
    virtual bool finish(std::string* error) = 0;
    virtual bool has_frames() const = 0;
    // Before the first frame: the music starts `seconds` later into the track.
    virtual bool skip_music(double seconds, std::string* error) = 0;
    virtual const char* video_codec() const = 0;
    virtual const char* audio_codec() const = 0; // null: no sound
};

// Sets up the muxer and the encoders; null with one line in *error. A music
// track that cannot be read is no error: *warning says so, the video is silent.
std::unique_ptr<VideoSink> open_video_sink(const VideoRecorderDesc& desc, std::string* warning, std::string* error);

} // namespace tribbles::record
