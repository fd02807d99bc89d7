#version 330 core
// Bodies into the shadow map: the instanced sphere, depth only, seen from the light.
#include "instance.glsl"

layout(location = 0) in vec3 a_position;
uniform mat4 u_caster_view_projection; // world -> light clip space

void main() {
    vec3 world = i_position_radius.xyz + rotate(i_orientation, a_position) * i_position_radius.w;
    gl_Position = u_caster_view_projection * vec4(world, 1.0);
}
