#version 330 core
// Floor and walls: world-space geometry (no model matrix) with the tangent
// frame the normal map needs.
#include "frame.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent; // xyz along +u, w: bitangent handedness
layout(location = 3) in vec2 a_uv;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_tangent;
out vec2 v_uv;

void main() {
    v_world = a_position;
    v_normal = a_normal;
    v_tangent = a_tangent;
    v_uv = a_uv;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
