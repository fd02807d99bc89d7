// What `--record PATH` (or F9) asks for: a folder of PNG frames, or a video
// file whose extension names the container. Pure (the caller says whether
// PATH is an existing folder), so every case is unit-tested.
#pragma once
#include <string>

namespace tribbles::record {

enum class Container { Mp4, Mkv, Webm };

// The encoders and muxer behind each container (container_spec() below).
struct ContainerSpec {
    const char* extension;   // ".mp4"
    const char* muxer;       // libavformat's name: "mp4", "matroska", "webm"
    const char* video_codec; // libavcodec encoder: "libx264", "libvpx-vp9"
    const char* audio_codec; // "aac" (FFmpeg's native), "libopus"
};
const ContainerSpec& container_spec(Container c);

struct RecordTarget {
    enum class Kind { PngFolder, Video, Unknown } kind = Kind::PngFolder;
    Container container = Container::Mp4; // Kind::Video
    std::string extension;                // Kind::Unknown: what was not understood
};

// ".mp4", ".mkv", ".webm" (any case): a video. An existing folder, or a path
// whose last part has no extension: a PNG folder. Anything else ("out.avi")
// is Unknown, so a typo never becomes a folder of PNGs.
RecordTarget classify_record_target(const std::string& path, bool is_existing_folder);

// The one line for an Unknown target.
std::string unknown_container_message(const RecordTarget& t);

} // namespace tribbles::record
