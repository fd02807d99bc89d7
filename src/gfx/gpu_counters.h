// Per-frame GPU counters from queries: fragment-shader invocations
// (ARB_pipeline_statistics_query, comparable across machines) and GPU time
// (GL_TIME_ELAPSED for the frame, GL_TIMESTAMP at marks between passes).
// The queries live in a ring (gfx/query_ring.h): results are read a few
// frames late and a frame whose slot is still busy goes unmeasured, so
// reading counters never stalls the pipeline. GPU time is only measured where
// gfx/timer_trust.h trusts the timers (not on llvmpipe); elsewhere CPU wall
// time with glFinish is the measure.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "gfx/gl_handles.h"
#include "gfx/query_ring.h"
#include "gfx/timer_trust.h"

namespace tribbles::gl {

constexpr int kMaxTimeMarks = 4; // mark() calls per frame that get a timestamp

struct GpuFrameResult {
    bool valid = false;
    double fragments = 0;   // fragment shader invocations
    bool timed = false;     // gpu_ms and mark_ms hold GPU times
    double gpu_ms = 0;      // GPU time between begin and end
    int marks = 0;          // mark() calls timed in this frame
    std::array<double, kMaxTimeMarks> mark_ms{}; // GPU ms from begin to each mark
};

class GpuCounters {
public:
    // After the context exists; timers are used only where `timers` trusts them.
    void init(const TimerTrust& timers);
    bool has_fragment_counts() const { return has_stats_; }
    bool has_gpu_time() const { return has_timer_; }
    const std::string& timer_reason() const { return timer_reason_; } // why no GPU time
    void begin_frame();
    void mark(); // a pass boundary: GPU time from begin_frame to here
    void end_frame();
    // Oldest finished frame's result; with wait=true blocks until it is there.
    GpuFrameResult collect(bool wait);
    std::uint64_t frames_skipped() const { return ring_.skipped(); }

private:
    static constexpr int kRing = 4;
    struct Slot {
        Query fragments, time;
        std::array<Query, kMaxTimeMarks + 1> stamps; // [0] at begin, then one per mark
        int marks = 0;
    };
    std::array<Slot, kRing> slots_;
    QueryRing ring_{kRing};
    Slot* current_ = nullptr; // the slot this frame measures into, or none
    bool has_stats_ = false, has_timer_ = false;
    std::string timer_reason_;
};

} // namespace tribbles::gl
