// The fur's knobs (fur.*): how many shells, their level of detail, what the
// shadow pass draws, how hair trembles, how it is coloured and shaded. Defaults are the `high` preset; the
// table beside them names them and gives the other presets.
#pragma once
#include "core/tunable.h"

namespace tribbles {

struct FurTunables {
    bool enabled = true;              // fur.enabled: draw shells at all
    int shells = 32;                  // fur.shells: shells per tribble at full detail
    bool lod = true;                  // fur.lod: fewer shells for smaller tribbles
    float lod_shells_per_pixel = 2;   // fur.lod_shells_per_pixel
    int lod_min_shells = 12;          // fur.lod_min_shells: the fewest shells LOD gives a tribble
    int shadow_shells = 3;            // fur.shadow_shells: most shells in the shadow map
    float shadow_solid = 0.7f;        // fur.shadow_solid: shadow shells up to this height cast solid, the rest only their rim (0: every shell tests its hair)
    bool shadow_rims = false;         // fur.shadow_rims: with fur.shadow_solid, the shells above the solid coat cast their rims
    bool instanced = true;            // fur.instanced: one draw for all shells (off: one per shell)
    float tremble = 0.12f;            // fur.tremble: tip tremble at beat 1, in fur depths
    float mesh_error_px = 0.5f;       // fur.mesh_error_px: shell silhouette error allowed (fur/shell_mesh_lod.h)
    float shadow_mesh_error = 0.5f;   // fur.shadow_mesh_error: the shadow shells' silhouette error allowed, map texels
    bool sky = true;                  // fur.sky: sky and floor light by strand direction
    float hair_hue = 20;              // fur.hair_hue: largest hue turn of one hair, degrees (0: off)
    bool palettes = true;             // fur.palettes: a seeded natural coat per tribble
    int self_shadow = 1;              // fur.self_shadow: 0 off, 1 analytic, 2+: marched in this many steps
    float rim = 0.8f;                 // fur.rim: light through the tips from behind (0: off)
    float fins = 0;                   // fur.fins: opacity of the fins at silhouettes (0: none drawn)
    float scale = 1;                  // fur.scale: the shells' resolution, share of the frame's (render/fur_target.h)
    int scale_min_height = 360;       // fur.scale_min_height: the reduced target is never shorter (pixels)
    int shadow_pcf = 0;               // fur.shadow_pcf: the shells' own shadow filter width (0: the scene's)
    float scale_sharpen = 1;          // fur.scale_sharpen: share of the finer hair mip kept at reduced resolution
    bool hair_trilinear = true;       // fur.hair_trilinear: the hair texture blends two mip levels (0: the nearest)
    bool vertex_light = true;         // fur.vertex_light: the light smooth across a shell per vertex (0: per fragment)
    int march = 1;                    // fur.march: 0 shells, 1 ray-marched coat, 2 the march lit per sample (render/fur_march.h)
    bool march_pixel_light = true;    // fur.march_pixel_light: the march's hair lit once per pixel, at its samples' mean
    bool march_pixel_tremble = false; // fur.march_pixel_tremble: the march's tremble once per pixel (0: per sample)
    bool march_fast_tremble = true;   // fur.march_fast_tremble: the march's tremble with sines in turns (0: sin, cos)
    bool march_skips = true;          // fur.march_skips: the march skips work a frame or tribble does not need (0: the same image, slower)
    bool march_screen_lod = true;     // fur.march_screen_lod: the march's hair mip level from screen derivatives (0: worked out per sample)
    bool scale_read_back = true;      // fur.scale_read_back: with fur.scale < 1 and the march, a depth that is no texture is read back and reduced on the CPU (0: copied by a blit)
    int scale_tile = 8;               // fur.scale_tile: with fur.scale < 1, composite only tiles this wide that reach coverage (0: every rectangle)
};

TunableTable<FurTunables> fur_tunable_table();

} // namespace tribbles
