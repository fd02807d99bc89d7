// A build configured with -DTRIBBLES_VIDEO=OFF has no FFmpeg: a video file
// is refused before the first frame; a folder of PNG frames still works.
#include "record/video_sink.h"

namespace tribbles::record {

std::unique_ptr<VideoSink> open_video_sink(const VideoRecorderDesc& desc, std::string*, std::string* error) {
    *error = "--record " + desc.path +
             ": this build has no video encoding (configured with -DTRIBBLES_VIDEO=OFF); record into a folder for PNG frames";
    return nullptr;
}

} // namespace tribbles::record
