#include "gfx/timer_trust.h"

#include "gfx/gl.h"

namespace tribbles::gl {

TimerTrust judge_timer_queries(const std::string& renderer, bool has_timer_query, int counter_bits) {
    if (!has_timer_query) return {false, "the context has no timer queries (ARB_timer_query)"};
    if (counter_bits < 30)
        return {false, "the timer counter has " + std::to_string(counter_bits) + " bits (fewer than 30)"};
    for (const char* software : {"llvmpipe", "softpipe", "swrast"})
        if (renderer.find(software) != std::string::npos)
            return {false, std::string(software) +
                               " is a software rasterizer: its timer queries time the queueing of commands, "
                               "not their execution"};
    return {true, ""};
}

TimerTrust current_timer_trust() {
    const GLubyte* name = glGetString(GL_RENDERER);
    const bool has = GLEW_VERSION_3_3 || GLEW_ARB_timer_query;
    GLint bits = 0;
    if (has) glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
    return judge_timer_queries(name ? reinterpret_cast<const char*>(name) : "", has, bits);
}

} // namespace tribbles::gl
