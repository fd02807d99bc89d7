#version 330 core
// Fur shells, per fragment: look up the hair under this point in the seeded
// hair layout. A hair exists up to its own length; it tapers toward its tip,
// its alpha falls and its colour brightens with height; roots are darker
// (shell occlusion): fur_hair.glsl. Lit by fur_shade() (fur_shading.glsl).
// The depth-only variant writes depth where the hair coverage exceeds 0.03,
// so fur casts shadows without holes. The fin variant (fur_fin.frag) reads
// its hair from the fins' side view instead of the layout.
#include "frame.glsl"
#include "fur_hair.glsl"
#ifndef FUR_DEPTH_ONLY // the depth-only variant needs no lighting
#include "lighting.glsl"
#endif

uniform sampler2DArray u_hair;
#ifndef FUR_DEPTH_ONLY
uniform float u_hair_lod_bias; // < 0 at reduced resolution (fur.scale_sharpen): the hair as fine as full resolution's
#endif

in vec3 v_hair_uvw;
in float v_height;
in vec3 v_world;
in vec3 v_normal;
in vec3 v_strand;
in vec3 v_color;
in float v_fade;
in float v_exponent;
in float v_slab;
in float v_shadow;       // from the shell vertices (fur.vert)
#ifdef FUR_VERTEX_LIGHT
in vec4 v_sky;           // fur_light() at the shell vertices (fur.vert)
in vec3 v_light;
#endif
#ifdef FUR_FIN // fins (fur_fin.vert): the hair seen from the side
uniform sampler2DArray u_fins;
in vec3 v_fin_uvw;
#endif
#ifndef FUR_DEPTH_ONLY
out vec4 o_color;
#endif

const float kFinShadeLift = 0.5;  // fins: how far toward the tips their hair is shaded

#ifndef FUR_DEPTH_ONLY
#include "fur_shading.glsl"
#endif

#ifdef FUR_DEPTH_SOLID
void main() {} // the inner coat blocks the light wherever it is: depth only
#else
void main() {
#ifdef FUR_DEPTH_ONLY
    // Two mip levels coarser: single hair tips are thinner than a shadow
    // texel and would alias into speckles; the filtered texel's hair density
    // against the 0.03 threshold gives the shadow a soft, solid rim instead.
    vec4 hair = texture(u_hair, v_hair_uvw, 2.0);
#elif defined(FUR_FIN)
    vec4 fin = texture(u_fins, v_fin_uvw);
    vec4 hair = vec4(0.0, 0.0, fin.gb); // the front hair's colour variation and phase
#else
    vec4 hair = texture(u_hair, v_hair_uvw, u_hair_lod_bias);
#endif
    float h = v_height;
#ifdef FUR_DEPTH_ONLY
    // Hair blocks the light where it is there, whatever the shell count: a
    // shadow shell stands for the slab of fur below it and blocks where hair
    // reaches the slab's middle. The coverage itself, not the count-matched
    // opacity, meets the threshold (low, so the coarse mip leaves no holes),
    // so more shadow shells only sample the hair finer and the shadow
    // converges (the benchmark's `shadow shells` rows).
    if (hair_coverage(hair, max(h - 0.5 * v_slab, 0.0)) * v_fade <= 0.03) discard;
#else
#ifdef FUR_FIN
    float a = fin.r * v_fade;
    // Seen from the side, the hair at a fin's height h lies behind the hair
    // above h that the grazing view crosses first: lit like that hair.
    h = mix(h, 1.0, kFinShadeLift);
#else
    float a = hair_alpha(hair, h, v_exponent, v_fade);
#endif
    if (a < 1.0 / 255.0) discard;
#ifdef FUR_VERTEX_LIGHT
    FurLight light = FurLight(v_sky.rgb, v_shadow, v_sky.a, v_light.x, v_light.y, v_light.z);
    vec3 color = fur_shade_lit(light, v_color, hair, h, fur_self_shadow_at(v_hair_uvw, hair, h, light.cosine));
#else
    vec3 color = fur_shade(v_color, hair, v_hair_uvw, h, normalize(v_normal), normalize(v_strand), v_world, v_shadow);
#endif
    o_color = vec4(encode_display(color), a);
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
    o_color = vec4(vec3(v_shadow), a);
#endif
#endif
}
#endif
