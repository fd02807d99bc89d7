#version 330 core
// Tribble bodies: one instanced unit sphere, placed by per-instance position,
// radius and orientation quaternion.
#include "frame.glsl"
#include "instance.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 6) in vec4 i_color;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;

void main() {
    vec3 n = rotate(i_orientation, a_normal);
    v_world = i_position_radius.xyz + n * i_position_radius.w;
    v_normal = n;
    v_color = i_color.rgb;
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}
