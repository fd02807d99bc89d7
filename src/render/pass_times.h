// Where a frame's time goes, pass by pass, for the benchmark. Measured only
// when asked (Renderer::set_pass_timing): each lap waits for the GL with
// glFinish, which serialises the frame, so the demo never pays for it.
// CPU wall time, because llvmpipe's timer queries are not usable
// (gfx/gpu_counters.h).
#pragma once
#include <chrono>

#include "gfx/gl.h"

namespace tribbles {

struct PassTimes {
    double shadow_ms = 0;  // shadow map: cores, room and fur depth from the light
    double opaque_ms = 0;  // clear, cores, room, sky, light marker
    double fur_ms = 0;     // fur shells (sorting, instance upload, the draw)
    double overlay_ms = 0; // text and beat meter
};

class PassClock {
public:
    explicit PassClock(bool on) : on_(on) {
        if (on_) {
            glFinish();
            last_ = std::chrono::steady_clock::now();
        }
    }
    // Milliseconds since the last lap, once the GL has finished; 0 when off.
    double lap() {
        if (!on_) return 0;
        glFinish();
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
        return ms;
    }

private:
    bool on_;
    std::chrono::steady_clock::time_point last_;
};

} // namespace tribbles
