// Whether a context's GPU timer queries (GL_TIME_ELAPSED, GL_TIMESTAMP) can be
// trusted, decided from what the context reports, so the rule is unit-tested.
// The rule: timer queries exist (GL 3.3 or ARB_timer_query) with a counter of
// at least 30 bits, and the renderer is not one of Mesa's software
// rasterizers (llvmpipe, softpipe, swrast). Those answer timer queries, but
// not with GPU time: llvmpipe's first TIME_ELAPSED is garbage and its
// timestamps mark when commands are queued, not when they run (it renders
// later, on its own threads), so CPU wall time with glFinish is the measure there.
#pragma once
#include <string>

namespace tribbles::gl {

struct TimerTrust {
    bool trusted = false;
    std::string reason; // why not (empty when trusted)
};

TimerTrust judge_timer_queries(const std::string& renderer, bool has_timer_query, int counter_bits);

// Reads GL_RENDERER, the extension and GL_QUERY_COUNTER_BITS of the current
// context and applies the rule above.
TimerTrust current_timer_trust();

} // namespace tribbles::gl
