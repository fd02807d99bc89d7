#version 330 core
// Tribble bodies: one instanced unit sphere, placed by per-instance position,
// radius and orientation quaternion. The shadow map point and depth slope
// are worked out per vertex and interpolated: the core's triangles are small
// and mostly under fur, so a pixel needs only the filtered lookup.
#include "frame.glsl"
#include "instance.glsl"
#include "shadow.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 6) in vec4 i_color;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_color;
out vec3 v_shadow; // light-space lookup point (shadow_coord)
out vec2 v_slope;  // shadow depth slope (shadow_slope)

void main() {
    vec3 n = rotate(i_orientation, a_normal);
    v_world = i_position_radius.xyz + n * i_position_radius.w;
    v_normal = n;
    v_color = i_color.rgb;
    v_shadow = shadow_coord(v_world, n);
    v_slope = shadow_slope(n);
    gl_Position = u_view_projection * vec4(v_world, 1.0);
}
