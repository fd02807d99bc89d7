#include "record/record_target.h"

#include <cctype>

#include "core/printable.h"

namespace tribbles::record {

const ContainerSpec& container_spec(Container c) {
    // H.264 + AAC play everywhere; Matroska carries the same streams; WebM is
    // the royalty-free pair browsers take (VP9 + Opus).
    static const ContainerSpec kSpecs[] = {
        {".mp4", "mp4", "libx264", "aac"},
        {".mkv", "matroska", "libx264", "aac"},
        {".webm", "webm", "libvpx-vp9", "libopus"},
    };
    return kSpecs[int(c)];
}

RecordTarget classify_record_target(const std::string& path, bool is_existing_folder) {
    RecordTarget t;
    if (is_existing_folder) return t;
    const std::size_t slash = path.find_last_of('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    const std::size_t dot = name.find_last_of('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) return t; // "frames", ".hidden", "a."
    std::string ext = name.substr(dot);
    for (char& ch : ext) ch = char(std::tolower((unsigned char)ch));
    for (Container c : {Container::Mp4, Container::Mkv, Container::Webm}) {
        if (ext == container_spec(c).extension) {
            t.kind = RecordTarget::Kind::Video;
            t.container = c;
            return t;
        }
    }
    t.kind = RecordTarget::Kind::Unknown;
    t.extension = name.substr(dot);
    return t;
}

std::string unknown_container_message(const RecordTarget& t) {
    return "--record: unknown container '" + printable(t.extension) +
           "' (a video is .mp4, .mkv or .webm; a folder without an extension gets a PNG per frame)";
}

} // namespace tribbles::record
