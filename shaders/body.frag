#version 330 core
#include "frame.glsl"
#include "lighting.glsl"

in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
out vec4 o_color;

void main() {
    vec3 color = shade_blinn_phong(v_color, normalize(v_normal), v_world, 0.35, 30.0, 1.0);
    o_color = vec4(encode_display(color), 1.0);
}
