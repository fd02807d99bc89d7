#version 330 core
// Fur shells, per fragment: look up the hair under this point in the seeded
// hair layout. A hair exists up to its own length; it tapers toward its tip,
// its alpha falls and its colour brightens with height; roots are darker
// (shell occlusion). Lit with Kajiya-Kay (strand tangent, not surface normal);
// the sky, self-shadowing and rim terms are in fur_shading.glsl.
// The depth-only variant writes depth where the hair coverage exceeds 0.03,
// so fur casts shadows without holes. The fin variant (fur_fin.frag) reads
// its hair from the fins' side view instead of the layout.
#include "frame.glsl"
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
#ifdef FUR_FIN // fins (fur_fin.vert): the hair seen from the side
uniform sampler2DArray u_fins;
in vec3 v_fin_uvw;
#endif
#ifndef FUR_DEPTH_ONLY
out vec4 o_color;
#endif

const float kBristle = 0.3;       // how much hairs stretch and shrink on a full beat
const float kTipAlpha = 0.4;      // opacity at the tips relative to the roots
const float kRootShade = 0.12;    // light reaching the roots, relative to the tips
const float kMinVariance = 0.0004; // spread of a single texel: a 0.02-high soft edge
const float kFinShadeLift = 0.5;  // fins: how far toward the tips their hair is shaded

// Per-hair tremble: on a beat each hair stretches in its own phase (a far,
// filtered texel's phases average out: the whole coat stretches together).
float hair_stretch(vec4 hair) {
    return 1.0 + kBristle * u_time_beat.y * sin(6.2831853 * hair.a + u_time_beat.x * 19.0);
}

// The share of hairs under this (filtered) texel that reach height h, from the
// mean and spread of the hair heights below it (fur/hair_layout.h): a logistic
// stand-in for the normal distribution's tail. One texel of a near tribble is
// one hair with a crisp edge; a far, mipmapped texel is a soft haze of many.
float hair_coverage(vec4 hair, float h) {
    float stretch = hair_stretch(hair);
    float mean = hair.r * stretch;
    float spread = sqrt(max(hair.g - hair.r * hair.r, kMinVariance)) * stretch;
    return 1.0 / (1.0 + exp(1.702 * (h - mean) / spread)) * mix(1.0, kTipAlpha, h);
}

// A shell's opacity: the coverage matched to the reference shell count,
// faded in when partial.
float hair_alpha(vec4 hair, float h) {
    float a = hair_coverage(hair, h);
    return (1.0 - pow(1.0 - min(a, 0.999), v_exponent)) * v_fade;
}

#ifndef FUR_DEPTH_ONLY
#include "fur_shading.glsl"
#endif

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
    float a = hair_alpha(hair, h);
#endif
    if (a < 1.0 / 255.0) discard;
    vec3 n = normalize(v_normal);
    vec3 t = normalize(v_strand);
    vec3 l = u_light_direction.xyz;
    vec3 v = normalize(u_eye.xyz - v_world);
    vec3 hv = normalize(l + v);

    // Each hair its own colour (seeded), darker at the root, a little brighter
    // toward the tip where more light gets in.
    float occlusion = mix(kRootShade, 1.0, h);
    vec3 albedo = hair_albedo(v_color, hair, h);

    // Kajiya-Kay: light scattered by a cylinder depends on the strand's angle
    // to the light, not on a surface normal.
    float tl = dot(t, l), th = dot(t, hv);
    // Pure Kajiya-Kay darkens hair pointing straight at the light (the top of a
    // ball under a high sun); real fur scatters some light there anyway.
    float diffuse = mix(sqrt(max(1.0 - tl * tl, 0.0)), 1.0, 0.4);
    float specular = pow(sqrt(max(1.0 - th * th, 0.0)), 60.0) * 0.12;
    // Hair on the side of the ball away from the light is in the ball's shade.
    float facing = clamp(dot(n, l) * 0.7 + 0.3, 0.0, 1.0);
    float lit = v_shadow * facing * fur_self_shadow(v_hair_uvw, hair, h, n, l, occlusion);
    vec3 color = albedo * fur_sky(n, t, occlusion) + (albedo * diffuse * 0.75 + vec3(specular)) * u_light_color.rgb * lit
               + fur_rim(albedo, n, v, l, h) * u_light_color.rgb * v_shadow;
    o_color = vec4(encode_display(color), a);
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
    o_color = vec4(vec3(v_shadow), a);
#endif
#endif
}
