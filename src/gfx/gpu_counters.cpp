#include "gfx/gpu_counters.h"

namespace tribbles::gl {

void GpuCounters::init(bool software_renderer) {
    has_stats_ = GLEW_ARB_pipeline_statistics_query;
    has_timer_ = (GLEW_ARB_timer_query || GLEW_VERSION_3_3) && !software_renderer;
    for (Slot& s : slots_) {
        if (has_stats_) s.fragments = make_query();
        if (has_timer_) s.time = make_query();
    }
}

void GpuCounters::begin_frame() {
    Slot& s = slots_[next_];
    active_ = (has_stats_ || has_timer_) && !s.pending;
    if (!active_) return;
    if (has_stats_) glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, s.fragments.get());
    if (has_timer_) glBeginQuery(GL_TIME_ELAPSED, s.time.get());
}

void GpuCounters::end_frame() {
    if (!active_) return;
    if (has_stats_) glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    if (has_timer_) glEndQuery(GL_TIME_ELAPSED);
    slots_[next_].pending = true;
    next_ = (next_ + 1) % kRing;
}

GpuFrameResult GpuCounters::collect(bool wait) {
    GpuFrameResult r;
    Slot& s = slots_[oldest_];
    if (!s.pending) return r;
    const GLuint probe = has_timer_ ? s.time.get() : s.fragments.get();
    GLuint available = GL_FALSE;
    glGetQueryObjectuiv(probe, GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available && !wait) return r;
    GLuint64 value = 0;
    if (has_stats_) {
        glGetQueryObjectui64v(s.fragments.get(), GL_QUERY_RESULT, &value);
        r.fragments = double(value);
    }
    if (has_timer_) {
        glGetQueryObjectui64v(s.time.get(), GL_QUERY_RESULT, &value);
        r.gpu_ms = double(value) * 1e-6;
    }
    r.valid = true;
    s.pending = false;
    oldest_ = (oldest_ + 1) % kRing;
    return r;
}

} // namespace tribbles::gl
