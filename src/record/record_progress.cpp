#include "record/record_progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tribbles::record {

void RecordProgress::begin(const std::string& what, std::optional<std::uint64_t> total, double now) {
    on_terminal_ = ::isatty(STDERR_FILENO) == 1;
    printed_ = false;
    what_ = what;
    total_ = total;
    start_ = now;
    last_print_ = -1;
}

std::string RecordProgress::line(const std::string& what, std::uint64_t done, std::optional<std::uint64_t> total,
                                 double elapsed) {
    char text[512];
    const double fps = elapsed > 0 ? double(done) / elapsed : 0.0;
    if (!total) {
        std::snprintf(text, sizeof text, "recording %s: frame %llu, %.1f fps", what.c_str(), (unsigned long long)done, fps);
        return text;
    }
    const long long left = fps > 0 ? (long long)(double(*total - std::min(done, *total)) / fps + 0.5) : 0;
    std::snprintf(text, sizeof text, "recording %s: frame %llu/%llu, %.1f fps, %lld:%02lld left", what.c_str(),
                  (unsigned long long)done, (unsigned long long)*total, fps, left / 60, left % 60);
    return text;
}

void RecordProgress::frame_done(std::uint64_t done, double now) {
    // Four times a second at most (and the last frame), so a fast run does
    // not spend its time on the terminal.
    const bool last = total_ && done >= *total_;
    if (!on_terminal_ || (!last && last_print_ >= 0 && now - last_print_ < 0.25)) return;
    last_print_ = now;
    std::fprintf(stderr, "\r%s\033[K", line(what_, done, total_, now - start_).c_str());
    printed_ = true;
}

void RecordProgress::end() {
    if (printed_) std::fputc('\n', stderr);
    printed_ = false;
}

} // namespace tribbles::record
