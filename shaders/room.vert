#version 330 core
// Floor and walls: world-space geometry (no model matrix) with the tangent
// frame the normal map needs. Every face is flat, so what depends only on
// the face (its frame, its material, how it faces the light, the shadow
// lookup's depth slope) is worked out here once and passed flat, and the
// shadow map point, affine in the position on a plane, is interpolated.
#include "frame.glsl"
#include "shadow.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_tangent; // xyz along +u, w: bitangent handedness
layout(location = 3) in vec2 a_uv;

out vec3 v_world;
out vec2 v_uv;
out vec3 v_shadow;            // light-space lookup point (shadow_coord)
flat out vec3 v_normal;       // the face's unit normal
flat out vec3 v_tangent;      // unit, along +u in the face
flat out vec3 v_bitangent;    // unit, along +v
flat out vec4 v_face;         // x: 1 on the floor, 0 on walls; y: light facing 0..1; zw: shadow depth slope

void main() {
    vec3 n = normalize(a_normal);
    vec3 t = normalize(a_tangent.xyz - n * dot(a_tangent.xyz, n));
    v_world = a_position;
    v_uv = a_uv;
    v_shadow = shadow_coord(a_position, n);
    v_normal = n;
    v_tangent = t;
    v_bitangent = cross(n, t) * a_tangent.w;
    // Surfaces turned away from the light get none, whatever their bumps say.
    float facing = clamp(dot(n, u_light_direction.xyz) * 20.0, 0.0, 1.0);
    v_face = vec4(n.y > 0.5 && a_position.y < 0.01 ? 1.0 : 0.0, facing, shadow_slope(n));
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
