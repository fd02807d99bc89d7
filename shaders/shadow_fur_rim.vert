#version 330 core
// The rim of a fur shadow shell (fur.shadow_solid, render/fur_rim_caster.h):
// a ring facing the light around the shell's centre, from the solid coat's
// edge out past the shell's silhouette, so only the band where the shell
// reaches beyond the solid coat is shaded. The shell is a sphere moved by
// the bend's mean (no tremble, as fur.vert places it without them).
#include "frame.glsl"
#include "instance.glsl"

layout(location = 0) in vec3 a_position;    // xy: a point of the unit circle; z: 0 inner edge, 1 outer
layout(location = 6) in vec4 i_bend_height; // xyz bend in fur depths (model space), w shell height 0..1
layout(location = 7) in vec4 i_color_fade;  // a: fade-in of this shell
layout(location = 8) in vec4 i_alpha;       // z: 1 / shells

uniform mat4 u_caster_view_projection;
uniform float u_core;         // core radius / radius
uniform float u_depth;        // fur depth / radius
uniform float u_solid_height; // shells up to it cast solid (shaders/fur.vert's FUR_DEPTH_SOLID)
uniform float u_ring_outer;   // 1 / cos(pi / segments): the ring's polygon holds the circle
uniform float u_solid_sag;    // metres the solid shell's facets may lie inside its sphere, plus a texel

out vec3 v_across;            // world offset from the shell's centre, across the light
flat out vec3 v_centre;       // the shell's centre
flat out vec3 v_solid_offset; // the solid shell's centre from it, across the light
flat out vec4 v_orientation;
flat out vec4 v_shell;        // radius (m), solid radius inside which the rim is dropped (m), height, slab
flat out float v_fade;

const float kRimInside = 0.98; // of the solid radius: the tremble left out of its centre leaves no crack

vec3 shell_centre(float h, float radius) {
    return i_position_radius.xyz + rotate(i_orientation, i_bend_height.xyz * (h * h * u_depth * radius));
}

void main() {
    float h = i_bend_height.w, slab = i_alpha.z, radius = i_position_radius.w;
    float hs = floor(u_solid_height / slab + 1e-3) * slab; // the outermost solid shell (0: the core)
    vec3 l = u_light_direction.xyz;
    vec3 right = normalize(cross(l, abs(l.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 up = cross(l, right);
    v_centre = shell_centre(h, radius);
    vec3 offset = shell_centre(hs, radius) - v_centre;
    v_solid_offset = offset - l * dot(offset, l);
    float r = radius * (u_core + u_depth * h), inside = kRimInside * radius * (u_core + u_depth * hs) - u_solid_sag;
    float ring = a_position.z > 0.5 ? r * u_ring_outer : max(inside - length(v_solid_offset), 0.0);
    v_across = (right * a_position.x + up * a_position.y) * ring;
    v_orientation = i_orientation;
    v_shell = vec4(r, inside, h, slab);
    v_fade = i_color_fade.a;
    gl_Position = u_caster_view_projection * vec4(v_centre + v_across, 1.0);
    if (h <= hs + 0.5 * slab) gl_Position = vec4(2.0, 2.0, 2.0, 1.0); // a solid shell: drawn by fur.vert
}
