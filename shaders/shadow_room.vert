#version 330 core
// Floor and walls into the shadow map: world-space geometry, depth only.
layout(location = 0) in vec3 a_position;
uniform mat4 u_caster_view_projection; // world -> light clip space

void main() { gl_Position = u_caster_view_projection * vec4(a_position, 1.0); }
