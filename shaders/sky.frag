#version 330 core
// A sky that follows the travelling light: deep blue overhead, paler at the
// horizon, warmer toward the sun and at dusk, with a soft glow around where
// the light comes from.
#include "frame.glsl"
#include "lighting.glsl"

in vec3 v_direction;
out vec4 o_color;

void main() {
    vec3 d = normalize(v_direction);
    vec3 l = u_light_direction.xyz;
    float day = smoothstep(0.0, 0.7, l.y);           // 0 at grazing, 1 high up
    vec3 sun = u_light_color.rgb / max(u_light_color.r, 1e-3);
    vec3 zenith = mix(vec3(0.05, 0.07, 0.16), vec3(0.10, 0.22, 0.48), day);
    vec3 horizon = mix(vec3(0.50, 0.30, 0.22), vec3(0.50, 0.62, 0.78), day);
    float up = clamp(d.y, 0.0, 1.0);
    vec3 color = mix(horizon, zenith, pow(up, 0.45));
    // toward^6 and toward^180 by squaring: pow is a log2 and an exp2
    // polynomial per pixel on llvmpipe, this a dozen products.
    float t1 = max(dot(d, l), 0.0), t2 = t1 * t1, t4 = t2 * t2, t16 = t4 * t4 * t4 * t4;
    float t32 = t16 * t16, t128 = t32 * t32 * t32 * t32;
    color += sun * (0.35 * (t4 * t2) * (1.0 - 0.6 * day) + 0.5 * (t128 * t32 * t16 * t4));
    // Below the horizon (seen over the walls from high up): fade to dusk.
    color *= mix(0.6, 1.0, smoothstep(-0.2, 0.0, d.y));
    o_color = vec4(encode_display(color), 1.0);
}
