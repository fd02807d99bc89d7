// The progress line of a recording on stderr, rewritten in place:
// "recording out.mp4: frame 40/120, 7.9 fps, 0:10 left". Only on a terminal:
// a log or a pipe gets nothing (ctest, CI, scripts).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace tribbles::record {

class RecordProgress {
public:
    // total: the frames the run will make (--frames), when known.
    void begin(const std::string& what, std::optional<std::uint64_t> total, double now_seconds);
    void frame_done(std::uint64_t frames_done, double now_seconds);
    void end(); // ends the line

    // The line itself (pure; tested).
    static std::string line(const std::string& what, std::uint64_t done, std::optional<std::uint64_t> total,
                            double elapsed_seconds);

private:
    bool on_terminal_ = false, printed_ = false;
    std::string what_;
    std::optional<std::uint64_t> total_;
    double start_ = 0, last_print_ = -1;
};

} // namespace tribbles::record
