#include "render/render_tunables.h"

namespace tribbles {

const TunableTable<ShadowTunables>& shadow_tunable_table() {
    using T = ShadowTunables;
    static const TunableTable<T> table = {
        // member           name                    min  max    low   med   ref
        {&T::enabled,       "shadow.enabled",       0,   1,    {1,    1,    1},
         "render the shadow map (set at start-up; off: the pass and the lookups cost nothing)"},
        // The knee (README, shadow sweep): 2048/3 is within 0.3 dB of 4096/3
        // at two thirds of its cost; below 2048 the error grows fast. Low:
        // 512 at 720p costs 6 ms of one thread instead of 17 for 1024, fur
        // region 0.9047 against 0.9053, shadow region 0.863 against 0.875
        // (docs/bench.md, where the frame's time goes).
        {&T::size,          "shadow.size",          512, 4096, {512,  2048, 4096},
         "shadow map resolution in texels per side: sharper shadows, more memory and fill"},
        {&T::pcf,           "shadow.pcf",           1,   7,    {1,    1,    7},
         "shadow filter box width in texels (set at start-up): softer edges, (k/2+1)^2 lookups per pixel"},
        {&T::slope_bias,    "shadow.slope_bias",    0,   16,   {2,    2,    2},
         "caster depth pushed back by its slope (glPolygonOffset factor): less acne, later contact"},
        {&T::constant_bias, "shadow.constant_bias", 0,   1000, {4,    4,    4},
         "caster depth pushed back by a constant (glPolygonOffset units): less acne, later contact"},
        {&T::normal_bias,   "shadow.normal_bias",   0,   8,    {1,    1,    1},
         "receiver lookup moved off the surface by this many texels where light grazes: no acne, thinner contact"},
        {&T::cache,         "shadow.cache",         0,   1,    {1,    1,    0},
         "keep the shadow map while light, frustum and casters are unchanged (no cost to the image)"},
        // 5 per pixel keeps every preset's map at 256 pixels wide and up
        // (2048 texels for 320 px, the bench's 640 px knee of 3.2 with room
        // for the power-of-two rounding); a thumbnail gets a small map.
        {&T::texels_per_pixel, "shadow.texels_per_pixel", 0, 64, {5, 5, 0},
         "map texels per pixel of the view's longer side, power of two up to shadow.size (0: always shadow.size)"},
        // Exact, but measured to save nothing: the walls are ~5% of the
        // shadow pass, about what the copy costs (docs/bench.md, 720p).
        {&T::static_cache,  "shadow.static_cache",  0,   1,    {0,    0,    0},
         "keep the walls' shadow depth while the light's frustum is unchanged; draw only tribbles over a copy (exact)"},
    };
    return table;
}

const TunableTable<RenderTunables>& render_tunable_table() {
    using T = RenderTunables;
    static const TunableTable<T> table = {
        {&T::cull,             "cull.enabled",       0, 1, {1, 1, 0},
         "skip tribbles outside the view frustum"},
        {&T::cores_first,      "render.cores_first", 0, 1, {1, 1, 1},
         "draw the opaque cores before the room, so the walls behind them fail the depth test unshaded"},
        // Exact (the test is conservative, render/room_shadow_reach.h) but
        // off: the patches' triangle edges cut 13% more 4x4 blocks of the
        // room, which cost more than the taps skipped (docs/bench.md).
        {&T::room_shadow_reach, "render.room_shadow_reach", 0, 1, {0, 0, 0},
         "draw the room's patches that no caster's shadow can reach without the shadow lookup (set at start-up; exact)"},
        // Within rounding (tile seams under a footprint's edge) but off: at
        // high it saves 3.3 ms on the headless run's first second, yet over
        // the whole flight, where a low light makes long footprints, it costs
        // 0.7-2.5 ms more; with one tap (low, medium) it never pays (docs/bench.md).
        {&T::floor_footprints, "render.floor_footprints", 0, 1, {0, 0, 0},
         "the floor's shadow lookup only inside the casters' footprints, the rest skipped by the stencil (set at start-up; within rounding)"},
        // Exact (outside the tiles the lookup returns full light). High: the
        // opaque pass 42.8 -> 39.5 ms one-thread on the headless run's first
        // second, 47 -> 40 over the flight; with one tap (low, medium) it saves nothing (docs/bench.md).
        // The reference keeps the lookup everywhere, as the truth.
        {&T::floor_shadow_tiles, "render.floor_shadow_tiles", 0, 1, {0, 0, 0},
         "the floor's shadow lookup only in the screen tiles a caster's floor footprint reaches, the rest drawn without it (set at start-up; exact)"},
        // Identical frames at high on the 720p flight, 85-90 dB at low (a
        // few core pixels where the bend opens the coat), for 6-7 ms of the
        // opaque pass at high and 3 at low (docs/bench.md). The reference
        // casts no solid coat, so there it does nothing.
        {&T::core_coat,        "render.core_coat",   0, 1, {1, 1, 1},
         "cores inside the fur's solid shadow coat drawn without direct light (set at start-up): their lookup finds the coat"},
        // The reference's 128 faint shells need it: in 8 bits each blend
        // rounds their shares away (render/float_target.h).
        {&T::float_color,      "render.float_color", 0, 1, {0, 0, 1},
         "compose in 32-bit float colour, copied to the screen once (set at start-up): faint fur shells add up exactly"},
        {&T::overlay,          "overlay.enabled",    0, 1, {1, 1, 1},
         "overlay in a window (frame time, camera mode, beat meter, key help): one small blended draw"},
        {&T::overlay_headless, "overlay.headless",   0, 1, {0, 0, 0},
         "overlay headless too (off: golden and benchmark frames hold no text that varies with timing)"},
    };
    return table;
}

} // namespace tribbles
