#include "gfx/gl_debug.h"

#include <cstdio>

#include "gfx/gl.h"

namespace tribbles::gl {
namespace {

std::uint64_t g_errors = 0;

void GLAPIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                 const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    if (type == GL_DEBUG_TYPE_ERROR) ++g_errors;
    std::fprintf(stderr, "tribbles: GL %s: %.*s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "message",
                 int(length), message);
}

} // namespace

void enable_debug_output() {
    if (!GLEW_KHR_debug) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, nullptr);
}

int drain_errors(const char* where) {
    int n = 0;
    for (GLenum e; (e = glGetError()) != GL_NO_ERROR && n < 64; ++n) {
        if (n == 0) std::fprintf(stderr, "tribbles: GL error 0x%04x in %s\n", e, where);
    }
    g_errors += std::uint64_t(n);
    return n;
}

std::uint64_t error_count() { return g_errors; }

} // namespace tribbles::gl

namespace tribbles {

TunableTable<GlTunables> gl_tunable_table() {
    constexpr double d = kDebugBuild;
    return {
        {&GlTunables::debug, "gl.debug", 0, 1, {d, d, d}, "log OpenGL errors and warnings through KHR_debug as they happen"},
    };
}

} // namespace tribbles
