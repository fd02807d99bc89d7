// Every tunable in one table: name, kind, range, value per preset (low,
// medium, high, reference) and what it trades. `--list-settings` prints this.
#include "app/tunables.h"

namespace tribbles {

#ifdef NDEBUG
constexpr double kDebugBuild = 0;
#else
constexpr double kDebugBuild = 1;
#endif

void register_tunables(Settings& s) {
    using K = TunableKind;
    const TunableDesc table[] = {
        // name              kind     min   max     low   med   high  ref
        {"fur.shells",       K::Int,  1,    128,   {8,    16,   32,   128},
         "fur shells per tribble at full detail: more is finer hair and more fragments"},
        {"fur.lod",          K::Bool, 0,    1,     {1,    1,    1,    0},
         "fewer shells for tribbles that cover fewer pixels"},
        {"shadow.enabled",   K::Bool, 0,    1,     {1,    1,    1,    1},
         "render the shadow map (off: the pass costs nothing)"},
        {"shadow.size",      K::Int,  512,  4096,  {1024, 2048, 2048, 4096},
         "shadow map resolution in texels per side: sharper shadows, more memory and fill"},
        {"shadow.pcf",       K::Int,  1,    7,     {1,    3,    3,    5},
         "shadow filter kernel width in texels (odd): softer edges, more lookups"},
        {"cull.enabled",     K::Bool, 0,    1,     {1,    1,    1,    0},
         "skip tribbles outside the view frustum"},
        {"physics.hz",       K::Int,  30,   1000,  {120,  120,  120,  120},
         "physics steps per simulated second: smaller steps, less penetration, more CPU"},
        {"physics.max_steps", K::Int, 1,    100,   {16,   16,   16,   16},
         "most physics steps one frame may catch up; beyond it time is dropped (no spiral of death)"},
        {"music.loop",       K::Bool, 0,    1,     {1,    1,    1,    1},
         "loop the track (0: the demo ends when the track does)"},
        {"music.buffers",    K::Int,  2,    16,    {4,    4,    4,    4},
         "OpenAL streaming buffers queued: more rides out longer frame stalls, more memory"},
        {"music.buffer_ms",  K::Int,  10,   500,   {60,   60,   60,   60},
         "length of each streaming buffer: longer rides out stalls, decodes in bigger bursts"},
        {"music.cache",      K::Bool, 0,    1,     {1,    1,    1,    1},
         "keep each track's beat analysis on disk and reuse it (0: analyse every start)"},
        {"gl.debug",         K::Bool, 0,    1,     {kDebugBuild, kDebugBuild, kDebugBuild, kDebugBuild},
         "log OpenGL errors and warnings through KHR_debug as they happen"},
    };
    for (const TunableDesc& d : table) s.add(d);
}

} // namespace tribbles
