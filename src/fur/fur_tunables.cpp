#include "fur/fur_tunables.h"

namespace tribbles {

TunableTable<FurTunables> fur_tunable_table() {
    using T = FurTunables;
    return {
        // member                  name                      min  max   low   med   ref
        {&T::enabled,              "fur.enabled",            0,   1,   {1,    1,    1},
         "draw fur shells at all (0: bare cores, to see what the fur costs)"},
        // low 12: drawn at half resolution at 720p (then fur.scale, now
        // render.scale), its 8 shells scored 0.88 against the reference there,
        // 12 shells 0.906.
        {&T::shells,               "fur.shells",             1,   128, {12,   16,   128},
         "fur shells per tribble at full detail: more is finer hair and more fragments"},
        {&T::lod,                  "fur.lod",                0,   1,   {1,    1,    0},
         "fewer shells for tribbles that cover fewer pixels"},
        // Presets chosen on the fur-region error (docs/bench.md): the worst
        // frames are far crowds at the fewest shells, so the floor matters
        // more than shells per pixel.
        {&T::lod_shells_per_pixel, "fur.lod_shells_per_pixel", 0.1, 4, {0.5,  1,    4},
         "with fur.lod: shells per pixel of projected fur depth; more is smoother hair, more fragments"},
        // Low 10: at its 0.6 render scale at 720p fur SSIM 0.9052 -> 0.9070
        // for 0.5% of the yardstick frames (docs/auto.md, Low's render scale).
        {&T::lod_min_shells,       "fur.lod_min_shells",     1,   128, {10,   8,    3},
         "with fur.lod: the fewest shells a tribble gets, however far (its fur keeps some depth)"},
        {&T::shadow_shells,        "fur.shadow_shells",      1,   128, {2,    2,    128},
         "most shells a tribble draws into the shadow map: fewer is cheaper, fuzzier shadows"},
        // The shadow pass's cost is its casters' fragments running the hair
        // test; under the inner shells' disc the outer shells change nothing
        // outside the coat (docs/light.md, Fur casters).
        {&T::shadow_solid,         "fur.shadow_solid",       0,   1,   {0.7,  0.7,  0},
         "shadow shells up to this height cast solid without the hair test, outer ones only where they reach past them (0: every shell tests its hair)"},
        {&T::shadow_rims,          "fur.shadow_rims",        0,   1,   {0,    0,    1},
         "with fur.shadow_solid: the shells above the solid coat cast their rims, the hair tested where the light meets them (0: the solid coat alone)"},
        {&T::instanced,            "fur.instanced",          0,   1,   {1,    1,    1},
         "all shells in one instanced draw (0: one draw call per shell, the 2007 way)"},
        {&T::tremble,              "fur.tremble",            0,   0.5, {0.12, 0.12, 0.12},
         "how far hair tips tremble on a full beat, in fur depths"},
        // Chosen on the fur-region error against the finest meshes at
        // 640x360 (docs/fur.md): at high 0.5 px costs 0.001 of SSIM, 1 px
        // 0.007, 2 px 0.02; low and medium have the least margin to spare.
        {&T::mesh_error_px,        "fur.mesh_error_px",      0,   4,   {1,    0.75, 0},
         "far tribbles get coarser shell meshes while the silhouette stays within this many pixels (0: finest always)"},
        {&T::shadow_mesh_error,    "fur.shadow_mesh_error",  0,   8,   {1,    0.75, 0},
         "the shadow shells' meshes are coarser while their silhouette stays within this many map texels (0: finest always)"},
        // The look in every light (docs/fur.md): each costs a few fragment
        // operations, the marched self-shadow a texture read per step.
        {&T::sky,                  "fur.sky",                0,   1,   {1,    1,    1},
         "sky and floor light on the fur by strand direction (0: one flat ambient)"},
        {&T::hair_hue,             "fur.hair_hue",           0,   45,  {20,   20,   20},
         "largest hue turn of one hair from its coat, degrees (0: hairs differ in brightness only)"},
        {&T::palettes,             "fur.palettes",           0,   1,   {1,    1,    1},
         "a seeded natural coat per tribble around the spawn colour (the pale one stays pale)"},
        {&T::self_shadow,          "fur.self_shadow",        0,   64,  {1,    1,    32},
         "fur shadowing itself along the light: 0 fixed root occlusion, 1 from the coat's density, N marched in N steps"},
        {&T::rim,                  "fur.rim",                0,   3,   {0.8,  0.8,  0.8},
         "light through the tips when the sun is behind a tribble (0: off)"},
        // Off everywhere: measured against the reference they cost more than
        // they give (docs/fur.md, Fins).
        {&T::fins,                 "fur.fins",               0,   2,   {0,    0,    0},
         "fins at silhouettes (Lengyel et al. 2001): side views of the hair on the edges there, this opaque (0: none)"},
        // Low 1: it draws the whole scene smaller instead (render.scale 0.6);
        // at 720p its fur alone at half resolution and composited cost more
        // (the composite's full-size pass) for the same error (docs/auto.md).
        {&T::scale,                "fur.scale",              0.25, 1,  {1,    1,    1},
         "shells drawn at this share of the frame's resolution, composited with a depth-aware upsample (1: full)"},
        {&T::scale_min_height,     "fur.scale_min_height",   1,   4320, {360, 360,  360},
         "with fur.scale < 1: the shells' target is never shorter than this (or the frame): small frames keep full resolution"},
        {&T::shadow_pcf,           "fur.shadow_pcf",         0,   7,   {0,    0,    0},
         "shadow filter width of the shells' per-vertex lookup, texels (set at start-up; 0: shadow.pcf's)"},
        // low 0.5: with fur.scale 0.5 (low's until it drew its whole scene
        // smaller) the coat at 720p scored 0.913 against the reference (0:
        // 0.906, 0.25: 0.911, 0.75: 0.913), at no cost.
        {&T::scale_sharpen,        "fur.scale_sharpen",      0,   1,   {0.5,  1,    1},
         "with fur.scale < 1: hair texture as fine as at full resolution (1) or as the reduced pixels (0)"},
        {&T::hair_trilinear,       "fur.hair_trilinear",     0,   1,   {1,    1,    1},
         "the hair texture blends two mip levels (trilinear, 8 texels) or reads the nearest (4)"},
        // Kajiya-Kay, the ball's shade, sky and rim per shell vertex
        // (shaders/fur_light.glsl): the fragment keeps only what its hair
        // texel decides. The reference lights every fragment.
        {&T::vertex_light,         "fur.vertex_light",       0,   1,   {1,    1,    0},
         "the shells' light that is smooth across them (Kajiya-Kay, sky, rim) per vertex, interpolated (0: per fragment)"},
        // On in every preset but the reference (docs/fur.md, Ray march): at
        // 720p, high's fur pass 30% cheaper for 0.002 of fur-region SSIM.
        {&T::march,                "fur.march",              0,   2,   {1,    1,    0},
         "the coat as shells (0), or ray-marched through the same shells in one draw per tribble (1), lit per sample (2: exact, slow); shells with fins or a marched self-shadow"},
        // The march's per-sample work, done once per pixel (docs/fur.md, Ray
        // march): the hair's own light at the mean of the samples weighted
        // by their shares of the composite (720p high: fur pass 10-25%
        // cheaper, fur SSIM 0.9776 -> 0.9729; low at its 0.6 render scale:
        // frame 79 -> 71 ms, fur SSIM 0.9082 -> 0.9052), and the tremble of the
        // outermost crossing for every sample (~10%, off: on a beat it moves
        // the near hairs' strands, a close-up's SSIM 0.91 against per sample).
        {&T::march_pixel_light,    "fur.march_pixel_light",  0,   1,   {1,    1,    0},
         "with fur.march: the hair's colour, strand light and self-shadow once per pixel at its samples' coverage-weighted mean (0: per sample)"},
        {&T::march_pixel_tremble,  "fur.march_pixel_tremble", 0,  1,   {0,    0,    0},
         "with fur.march: the beat's tremble once per pixel, the outermost crossing's, for every sample (0: per sample)"},
        // On a beat, ~3% of the march's time for a PSNR of 78 dB against sin
        // and cos (docs/fur.md, Ray march).
        {&T::march_fast_tremble,   "fur.march_fast_tremble", 0,   1,   {1,    1,    0},
         "with fur.march: the beat's tremble with sines in turns (a parabola, within 0.0011) and no cross products (0: sin and cos, as the shells)"},
        // Exact (docs/fur.md, Ray march): off the beat (every --no-music
        // frame) a program without the tremble and the hairs' stretch, and
        // one sphere a crossing for a tribble whose bend never meets the
        // inward clamp. 0 is the tests' and the probe's yardstick.
        {&T::march_skips,          "fur.march_skips",        0,   1,   {1,    1,    1},
         "with fur.march: skip what a frame or a tribble does not need (the tremble and stretch off the beat, the inward clamp's spheres for a short bend); 0 computes it all, the same image"},
        // The hair's mip level from the quad's screen derivatives of the
        // layout coordinate (docs/fur.md, Ray march): 720p high's fur pass
        // ~6% cheaper for 0.0005 of fur-region SSIM against the reference.
        {&T::march_screen_lod,     "fur.march_screen_lod",   0,   1,   {1,    1,    1},
         "with fur.march=1: the hair's mip level from the screen derivatives of each shell's crossings, as a shell fragment's (0: worked out per sample from the ray's)"},
        // Exact (docs/fur.md, Fur at reduced resolution): on llvmpipe reading
        // OSMesa's depth back costs a copy, a blit of it a full-screen draw.
        {&T::scale_read_back,      "fur.scale_read_back",    0,   1,   {1,    1,    1},
         "with fur.scale < 1 and fur.march: where the frame's depth is no texture, it is read back and reduced on the CPU (0: copied by a blit and reduced by a pass)"},
        // Exact (docs/fur.md, Fur at reduced resolution): on the flight two
        // thirds of the tribbles' rectangles have nothing to composite.
        {&T::scale_tile,           "fur.scale_tile",         0,   64,  {8,    8,    8},
         "with fur.scale < 1: the coverage is read back and the composite shades only tiles this many pixels wide that reach it (0: all the tribbles' rectangles)"},
    };
}

} // namespace tribbles
