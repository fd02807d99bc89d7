#version 330 core
// A small sun: a hot core that fades into a soft halo, added onto the frame.
#include "frame.glsl"

in vec2 v_offset;
out vec4 o_color;

void main() {
    float r = length(v_offset);
    if (r > 1.0) discard;
    vec3 tint = u_light_color.rgb / max(max(u_light_color.r, u_light_color.g), u_light_color.b);
    float core = 1.0 - smoothstep(0.14, 0.2, r);
    float halo = exp(-r * r * 9.0) * (1.0 - r);
    o_color = vec4(mix(tint, vec3(1.0), 0.6) * core + tint * halo * 0.8, 1.0);
}
