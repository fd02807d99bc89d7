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
        {"physics.iterations", K::Int, 1,   100,   {8,    10,   10,   30},
         "solver sweeps per step: firmer stacks and crowds, more CPU per step"},
        {"physics.sleep",    K::Bool, 0,    1,     {1,    1,    1,    1},
         "let tribbles at rest sleep (skipped by the solver) until something touches them"},
        {"physics.ccd",      K::Bool, 0,    1,     {1,    1,    1,    1},
         "swept-sphere collision for bodies moving over half their radius per step: no tunnelling"},
        {"physics.jump_scale", K::Float, 0, 100,   {1,    1,    1,    1},
         "take-off speed of every jump times this; 0 switches jumping off (a stress knob, not quality)"},
        {"physics.beat_boost", K::Float, 0, 4,     {0.6,  0.6,  0.6,  0.6},
         "jumps start this much faster at full beat energy (0: the music does not move them)"},
        {"physics.scripted", K::Bool, 0,    1,     {1,    1,    1,    1},
         "the special tribble: a kinematic ball rolling along a closed B-spline through the crowd"},
        {"gl.debug",         K::Bool, 0,    1,     {kDebugBuild, kDebugBuild, kDebugBuild, kDebugBuild},
         "log OpenGL errors and warnings through KHR_debug as they happen"},
    };
    for (const TunableDesc& d : table) s.add(d);
}

} // namespace tribbles
