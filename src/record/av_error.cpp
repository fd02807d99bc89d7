#include "record/av_error.h"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

namespace tribbles::record {

std::string av_error_text(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

void quiet_ffmpeg_log() { av_log_set_level(AV_LOG_FATAL); }

} // namespace tribbles::record
