#include "gfx/gpu_counters.h"

namespace tribbles::gl {

void GpuCounters::init(const TimerTrust& timers) {
    has_stats_ = GLEW_ARB_pipeline_statistics_query;
    has_timer_ = timers.trusted;
    timer_reason_ = timers.reason;
    for (Slot& s : slots_) {
        if (has_stats_) s.fragments = make_query();
        if (!has_timer_) continue;
        s.time = make_query();
        for (Query& q : s.stamps) q = make_query();
    }
}

void GpuCounters::begin_frame() {
    const int slot = (has_stats_ || has_timer_) ? ring_.begin() : -1;
    current_ = slot < 0 ? nullptr : &slots_[std::size_t(slot)];
    if (!current_) return;
    current_->marks = 0;
    if (has_stats_) glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, current_->fragments.get());
    if (has_timer_) {
        glQueryCounter(current_->stamps[0].get(), GL_TIMESTAMP);
        glBeginQuery(GL_TIME_ELAPSED, current_->time.get());
    }
}

void GpuCounters::mark() {
    if (!current_ || !has_timer_ || current_->marks == kMaxTimeMarks) return;
    glQueryCounter(current_->stamps[std::size_t(++current_->marks)].get(), GL_TIMESTAMP);
}

void GpuCounters::end_frame() {
    if (!current_) return;
    if (has_stats_) glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    if (has_timer_) glEndQuery(GL_TIME_ELAPSED);
    ring_.end();
    current_ = nullptr;
}

GpuFrameResult GpuCounters::collect(bool wait) {
    GpuFrameResult r;
    const int oldest = ring_.oldest();
    if (oldest < 0) return r;
    Slot& s = slots_[std::size_t(oldest)];
    // The frame's last query: once it is there, all of the slot's are.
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
        r.timed = true;
        r.gpu_ms = double(value) * 1e-6;
        GLuint64 start = 0;
        glGetQueryObjectui64v(s.stamps[0].get(), GL_QUERY_RESULT, &start);
        r.marks = s.marks;
        for (int i = 0; i < s.marks; ++i) {
            glGetQueryObjectui64v(s.stamps[std::size_t(i + 1)].get(), GL_QUERY_RESULT, &value);
            r.mark_ms[std::size_t(i)] = value > start ? double(value - start) * 1e-6 : 0.0;
        }
    }
    r.valid = true;
    ring_.pop();
    return r;
}

} // namespace tribbles::gl
