// FFmpeg's error codes as words, and its log kept off stderr: the demo
// reports failures itself, in one line each.
#pragma once
#include <string>

namespace tribbles::record {

// "Permission denied", "Invalid argument", ... for an AVERROR code.
std::string av_error_text(int code);

// Lets only FFmpeg's errors through its log (libx264 would print its
// settings on every open); called before the first FFmpeg call.
void quiet_ffmpeg_log();

} // namespace tribbles::record
