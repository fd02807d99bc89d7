// The renderer's knobs: the shadow map (shadow.*) and what the passes skip
// or show (cull.enabled, render.cores_first, render.float_color,
// render.room_shadow_reach, render.core_coat,
// render.floor_footprints, render.floor_shadow_tiles, overlay.*).
// Defaults are the `high` preset; the tables beside them name them and give
// the other presets.
#pragma once
#include "core/tunable.h"

namespace tribbles {

struct ShadowTunables {
    bool enabled = true;        // shadow.enabled (at init; off later: the pass is skipped)
    int size = 2048;            // shadow.size, texels per side
    int pcf = 3;                // shadow.pcf, filter box width in texels (1..7), compiled into receivers
    float slope_bias = 2;       // shadow.slope_bias, glPolygonOffset factor in the caster pass
    float constant_bias = 4;    // shadow.constant_bias, glPolygonOffset units
    float normal_bias = 1;      // shadow.normal_bias, receiver normal offset in texels
    bool cache = true;          // shadow.cache: keep the map while nothing it shows changed
    float texels_per_pixel = 5; // shadow.texels_per_pixel: map size follows the view (light/shadow_map_size.h)
    bool static_cache = false;  // shadow.static_cache: keep the walls' depth, redraw only moving casters
};

struct RenderTunables {
    bool cull = true;             // cull.enabled: skip tribbles outside the view frustum
    bool cores_first = true;      // render.cores_first: opaque cores before the room
    bool float_color = false;     // render.float_color: compose in float colour (render/float_target.h)
    bool room_shadow_reach = false; // render.room_shadow_reach: room patches no shadow reaches skip the lookup
    bool floor_footprints = false; // render.floor_footprints: the floor's shadow lookup only where a caster's shadow can fall
    bool floor_shadow_tiles = true; // render.floor_shadow_tiles: the same by screen tiles, the floor's triangles kept
    bool core_coat = true;        // render.core_coat: cores under the fur's solid shadow coat take no direct light
    bool overlay = true;          // overlay.enabled: in a window
    bool overlay_headless = false; // overlay.headless
};

const TunableTable<ShadowTunables>& shadow_tunable_table();
const TunableTable<RenderTunables>& render_tunable_table();

} // namespace tribbles
