// GL error reporting. With KHR_debug (debug builds, or --set gl.debug=1) the
// driver's messages are logged as they happen; glGetError is also polled once
// per frame so a run can report how many errors it saw (a test asserts zero).
#pragma once
#include <cstdint>

#include "core/tunable.h"

namespace tribbles {

#ifdef NDEBUG
inline constexpr bool kDebugBuild = false;
#else
inline constexpr bool kDebugBuild = true;
#endif

// The GL knob (gl.debug); on by default in debug builds only.
struct GlTunables {
    bool debug = kDebugBuild;
};
TunableTable<GlTunables> gl_tunable_table();

} // namespace tribbles

namespace tribbles::gl {

// Turns on synchronous KHR_debug output to stderr where the context has it.
void enable_debug_output();

// Drains glGetError(); returns how many errors were pending (and logs them
// once with `where`).
int drain_errors(const char* where);

// Errors seen by both paths since start.
std::uint64_t error_count();

} // namespace tribbles::gl
