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
        {"fur.enabled",      K::Bool, 0,    1,     {1,    1,    1,    1},
         "draw fur shells at all (0: bare cores, to see what the fur costs)"},
        {"fur.shells",       K::Int,  1,    128,   {8,    16,   64,   128},
         "fur shells per tribble at full detail: more is finer hair and more fragments"},
        {"fur.lod",          K::Bool, 0,    1,     {1,    1,    1,    0},
         "fewer shells for tribbles that cover fewer pixels"},
        // Presets chosen on the fur-region error (README, Benchmark): the
        // worst frames are far crowds at the fewest shells, so the floor
        // matters more than shells per pixel.
        {"fur.lod_shells_per_pixel", K::Float, 0.1, 4, {0.5,  1,    2,    4},
         "with fur.lod: shells per pixel of projected fur depth; more is smoother hair, more fragments"},
        {"fur.lod_min_shells", K::Int, 1,   128,   {6,    8,    12,   3},
         "with fur.lod: the fewest shells a tribble gets, however far (its fur keeps some depth)"},
        {"fur.shadow_shells", K::Int, 1,    128,   {2,    2,    3,    128},
         "most shells a tribble draws into the shadow map: fewer is cheaper, fuzzier shadows"},
        {"fur.instanced",    K::Bool, 0,    1,     {1,    1,    1,    1},
         "all shells in one instanced draw (0: one draw call per shell, the 2007 way)"},
        {"fur.tremble",      K::Float, 0,   0.5,   {0.12, 0.12, 0.12, 0.12},
         "how far hair tips tremble on a full beat, in fur depths"},
        {"shadow.enabled",   K::Bool, 0,    1,     {1,    1,    1,    1},
         "render the shadow map (set at start-up; off: the pass and the lookups cost nothing)"},
        // The knee (README, shadow sweep): 2048/3 is within 0.3 dB of 4096/3
        // at two thirds of its cost; below 2048 the error grows fast.
        {"shadow.size",      K::Int,  512,  4096,  {1024, 2048, 2048, 4096},
         "shadow map resolution in texels per side: sharper shadows, more memory and fill"},
        {"shadow.pcf",       K::Int,  1,    7,     {1,    1,    3,    7},
         "shadow filter box width in texels (set at start-up): softer edges, (k/2+1)^2 lookups per pixel"},
        {"shadow.slope_bias", K::Float, 0,  16,    {2,    2,    2,    2},
         "caster depth pushed back by its slope (glPolygonOffset factor): less acne, later contact"},
        {"shadow.constant_bias", K::Float, 0, 1000, {4,   4,    4,    4},
         "caster depth pushed back by a constant (glPolygonOffset units): less acne, later contact"},
        {"shadow.normal_bias", K::Float, 0, 8,     {1,    1,    1,    1},
         "receiver lookup moved off the surface by this many texels where light grazes: no acne, thinner contact"},
        {"shadow.cache",     K::Bool, 0,    1,     {1,    1,    1,    0},
         "keep the shadow map while light, frustum and casters are unchanged (no cost to the image)"},
        {"light.speed",      K::Float, 0,   60,    {1,    1,    1,    1},
         "loops per minute of the travelling light along its path (0 holds it at the start)"},
        {"light.pin",        K::Bool, 0,    1,     {0,    0,    0,    0},
         "hold the light at light.azimuth / light.elevation instead of its path (tests, screenshots)"},
        {"light.azimuth",    K::Float, 0,   360,   {35,   35,   35,   35},
         "pinned light's compass direction in degrees: 0 shines from -z, 90 from +x"},
        {"light.elevation",  K::Float, 1,   90,    {45,   45,   45,   45},
         "pinned light's height above the horizon in degrees: 90 is straight overhead"},
        {"cull.enabled",     K::Bool, 0,    1,     {1,    1,    1,    0},
         "skip tribbles outside the view frustum"},
        {"render.cores_first", K::Bool, 0,  1,     {1,    1,    1,    1},
         "draw the opaque cores before the room, so the walls behind them fail the depth test unshaded"},
        {"physics.hz",       K::Int,  30,   1000,  {120,  120,  120,  120},
         "physics steps per simulated second: smaller steps, less penetration, more CPU"},
        {"physics.max_steps", K::Int, 1,    100,   {16,   16,   16,   16},
         "most physics steps one frame may catch up; beyond it time is dropped (no spiral of death)"},
        {"camera.blend_seconds", K::Float, 0, 5,   {1.2,  1.2,  1.2,  1.2},
         "shortest crossover of a camera mode switch, seconds (long ways take longer; 0: a cut)"},
        {"overlay.enabled",  K::Bool, 0,    1,     {1,    1,    1,    1},
         "overlay in a window (frame time, camera mode, beat meter, key help): one small blended draw"},
        {"overlay.headless", K::Bool, 0,    1,     {0,    0,    0,    0},
         "overlay headless too (off: golden and benchmark frames hold no text that varies with timing)"},
        {"music.loop",       K::Bool, 0,    1,     {1,    1,    1,    1},
         "loop the track (0: the demo ends when the track does)"},
        {"music.buffers",    K::Int,  2,    16,    {4,    4,    4,    4},
         "OpenAL streaming buffers queued: more rides out longer frame stalls, more memory"},
        {"music.buffer_ms",  K::Int,  10,   500,   {60,   60,   60,   60},
         "length of each streaming buffer: longer rides out stalls, decodes in bigger bursts"},
        {"music.cache",      K::Bool, 0,    1,     {1,    1,    1,    1},
         "keep each track's beat analysis on disk and reuse it (0: analyse every start)"},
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
        {"bench.physics",    K::Bool, 0,    1,     {1,    1,    1,    1},
         "--bench also runs the physics benchmark (step cost, time-step error): about a minute"},
        {"bench.music",      K::Bool, 0,    1,     {1,    1,    1,    1},
         "--bench also runs the music benchmark (beat accuracy, analysis time): about a minute"},
    };
    for (const TunableDesc& d : table) s.add(d);
}

} // namespace tribbles
