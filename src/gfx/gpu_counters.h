// Per-frame GPU counters from queries: fragment-shader invocations
// (ARB_pipeline_statistics_query, comparable across machines) and GPU time
// (ARB_timer_query). Results are read a few frames late so a window never
// stalls on them; headless runs read them at once (the frame is finished).
// llvmpipe's timer queries are not usable (the first TIME_ELAPSED is garbage,
// timestamps mark when commands are queued, not run), so on a software
// renderer GPU time is not reported and CPU wall time with glFinish is the
// measure.
#pragma once
#include <array>
#include <cstdint>

#include "gfx/gl_handles.h"

namespace tribbles::gl {

struct GpuFrameResult {
    bool valid = false;
    double fragments = 0;   // fragment shader invocations
    double gpu_ms = 0;      // GPU time between begin and end
};

class GpuCounters {
public:
    void init(bool software_renderer); // after the context exists
    bool has_fragment_counts() const { return has_stats_; }
    bool has_gpu_time() const { return has_timer_; }
    // Skips measuring (and never stalls) when every slot still waits for the GPU.
    void begin_frame();
    void end_frame();
    // Oldest finished frame's result; with wait=true blocks for the newest.
    GpuFrameResult collect(bool wait);

private:
    static constexpr int kRing = 4;
    struct Slot {
        Query fragments, time;
        bool pending = false;
    };
    std::array<Slot, kRing> slots_;
    int next_ = 0;    // slot the next frame uses
    int oldest_ = 0;  // oldest pending slot
    bool active_ = false; // this frame is being measured
    bool has_stats_ = false, has_timer_ = false;
};

} // namespace tribbles::gl
