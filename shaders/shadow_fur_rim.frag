#version 330 core
// The rim of a fur shadow shell (shadow_fur_rim.vert): where the light ray
// through this point meets the shell on its lit side, the shell blocks it
// as a shell drawn into the map would (shaders/fur.frag's FUR_DEPTH_ONLY):
// where the hair reaches the middle of the slab below, and at that depth.
#include "frame.glsl"
#include "quaternion.glsl"
#include "fur_hair.glsl"
#include "fur_march_geometry.glsl"

uniform sampler2DArray u_hair;
uniform mat4 u_caster_view_projection;

in vec3 v_across;
flat in vec3 v_centre;
flat in vec3 v_solid_offset;
flat in vec4 v_orientation;
flat in vec4 v_shell;
flat in float v_fade;

void main() {
    float r = v_shell.x, d2 = dot(v_across, v_across);
    vec3 from_solid = v_across - v_solid_offset;
    // Beyond the shell, or over the solid coat (whose depth the map has).
    if (d2 > r * r || dot(from_solid, from_solid) < v_shell.y * v_shell.y) discard;
    vec3 p = v_across + u_light_direction.xyz * sqrt(r * r - d2); // on the shell, facing the light
    vec3 n = rotate_inverse(v_orientation, p / r);                  // unit sphere point, model space
    vec3 u, v, f;
    float layer = cube_face(n, u, v, f);
    vec2 uv = unwarp_cube(vec2(dot(n, u), dot(n, v))) * 0.5 + 0.5;
    // Two levels coarser, as the shells read it.
    vec4 hair = texture(u_hair, vec3(uv, layer), 2.0);
    if (hair_coverage(hair, max(v_shell.z - 0.5 * v_shell.w, 0.0)) * v_fade <= 0.03) discard;
    gl_FragDepth = (u_caster_view_projection * vec4(v_centre + p, 1.0)).z * 0.5 + 0.5; // orthographic: w is 1
}
