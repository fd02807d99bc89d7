// Blinn-Phong lighting from the one directional light, in linear RGB, and the
// conversion to display values (the framebuffer is not sRGB-capable
// everywhere, so the shaders encode gamma themselves).
#include "sky_light.glsl"

// The highlight's n.h to the shininess: pow, a log2 and an exp2 polynomial
// per pixel on llvmpipe, unless the includer knows its power and defines
// BLINN_PHONG_POWER(x, s) as products (body.frag).
#ifndef BLINN_PHONG_POWER
#define BLINN_PHONG_POWER(x, s) pow(x, s)
#endif

// `lit` is 1 where the light reaches the surface, 0 in full shadow.
vec3 shade_blinn_phong(vec3 albedo, vec3 n, vec3 world_pos, float specular, float shininess, float lit) {
    vec3 l = u_light_direction.xyz;
    vec3 v = normalize(u_eye.xyz - world_pos);
    vec3 h = normalize(l + v);
    float n_dot_l = max(dot(n, l), 0.0);
    // Normalised Blinn-Phong: the highlight keeps its energy as it narrows.
    float spec = n_dot_l > 0.0 ? specular * (shininess + 8.0) / 25.13 * BLINN_PHONG_POWER(max(dot(n, h), 0.0), shininess) : 0.0;
    vec3 direct = (albedo * n_dot_l + vec3(spec) * n_dot_l) * u_light_color.rgb * lit;
    vec3 ambient = albedo * sky_light(n);
    return direct + ambient;
}

// Reinhard-style shoulder above 0.8 so bright highlights roll off instead of
// clipping: [0, inf) to [0, 1).
vec3 display_shoulder(vec3 linear_rgb) {
    vec3 c = max(linear_rgb, vec3(0.0));
    vec3 over = max(c - 0.8, vec3(0.0));
    return min(c, vec3(0.8)) + over / (1.0 + over * 5.0);
}

// The display encoding's definition: the shoulder, then gamma 1/2.2.
vec3 encode_display_exact(vec3 linear_rgb) { return pow(display_shoulder(linear_rgb), vec3(1.0 / 2.2)); }

// What every pixel uses: encode_display_exact() within 0.15/255 without pow
// (llvmpipe's pow is a polynomial log2 and exp2 per channel): x^(1/2.2) on
// [0, 1] fitted (minimax) with x^(1/2), x^(1/4), x, x^(3/2) and x^2.
vec3 encode_display(vec3 linear_rgb) {
    vec3 c = display_shoulder(linear_rgb);
    vec3 s = sqrt(c), q = sqrt(s);
    return s * (1.1367646 + 0.40395006 * c) + 0.041620203 * q + c * (-0.42538274 - 0.15749016 * c);
}
