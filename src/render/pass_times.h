// Where a frame's time goes, pass by pass, for the benchmark. Measured only
// when asked (Renderer::set_pass_timing): each lap waits for the GL with
// glFinish, which serialises the frame, so the demo never pays for it.
// CPU wall time; where timer queries are trusted (gfx/timer_trust.h) the
// same passes also come as GPU time from timestamps (gpu_pass_times).
#pragma once
#include <chrono>

#include "core/cpu_clock.h"
#include "gfx/gl.h"
#include "gfx/gpu_counters.h"

namespace tribbles {

struct PassTimes {
    double shadow_ms = 0;  // shadow map: cores, room and fur depth from the light
    double opaque_ms = 0;  // clear, cores, room, sky, light marker
    double fur_ms = 0;     // fur shells (sorting, instance upload, the draw)
    double overlay_ms = 0; // text and beat meter
};

// GPU time per pass from a frame's timestamps (Renderer::draw marks the end
// of shadow, opaque, fur and overlay, in that order); zeros when not timed.
inline PassTimes gpu_pass_times(const gl::GpuFrameResult& r) {
    PassTimes t;
    if (!r.timed || r.marks < 4) return t;
    t.shadow_ms = r.mark_ms[0];
    t.opaque_ms = r.mark_ms[1] - r.mark_ms[0];
    t.fur_ms = r.mark_ms[2] - r.mark_ms[1];
    t.overlay_ms = r.mark_ms[3] - r.mark_ms[2];
    return t;
}

class PassClock {
public:
    explicit PassClock(bool on) : on_(on) {
        if (on_) {
            glFinish();
            last_ = std::chrono::steady_clock::now();
            last_cpu_ = thread_cpu_ms();
        }
    }
    // Milliseconds since the last lap, once the GL has finished; 0 when off.
    // `cpu`, when given, gets this thread's CPU time over the same lap.
    double lap(double* cpu = nullptr) {
        if (!on_) return 0;
        glFinish();
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
        const double cpu_now = thread_cpu_ms();
        if (cpu) *cpu = cpu_now - last_cpu_;
        last_ = now;
        last_cpu_ = cpu_now;
        return ms;
    }

private:
    bool on_;
    std::chrono::steady_clock::time_point last_;
    double last_cpu_ = 0;
};

} // namespace tribbles
