#version 330 core
// Tribble bodies: per-pixel Blinn-Phong under the shadow-mapped light.
#include "frame.glsl"
// x^30 (the shininess below) by squaring instead of pow.
float power30(float x) {
    float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
    return x8 * x8 * x8 * x4 * x2;
}
#define BLINN_PHONG_POWER(x, s) power30(x)
#include "lighting.glsl"
#include "shadow.glsl"

in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
in vec3 v_shadow; // body.vert
in vec2 v_slope;
out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal);
    // The side turned away gets no direct light: no need to ask the shadow map.
    float lit = dot(n, u_light_direction.xyz) > 0.0 ? shadow_visibility(v_shadow, v_slope) : 0.0;
#if defined(BODY_UNDER_FUR_COAT) && !defined(OUTPUT_SHADOW_TERM)
    // render.core_coat: the fur's solid shadow coat lies between every core
    // and the light (render/core_coat.h), so the lookup above finds shadow
    // and only the sky and bounce light reach the core.
    vec3 color = v_color * sky_light(n);
#else
    vec3 color = shade_blinn_phong(v_color, n, v_world, 0.35, 30.0, lit);
#endif
    o_color = vec4(encode_display(color), 1.0);
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
    o_color = vec4(vec3(dot(n, u_light_direction.xyz) > 0.0 ? lit : 1.0), 1.0);
#endif
}
