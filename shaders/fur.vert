#version 330 core
// Fur shells: an instance is one shell of one tribble. The unit cube-sphere is
// scaled out to the shell's radius and pushed along the tribble's bend vector
// (gravity + motion, already in model space) and the beat's tremble, more the
// farther out the shell: fur/fur_bend.cpp is the reference of this math.
#include "frame.glsl"
#include "instance.glsl"
#include "fur_bend.glsl"
#ifndef FUR_DEPTH_ONLY
// Fur is shadowed per shell vertex: the lookup (k x k taps) would otherwise
// run on every fragment of every shell, and a soft fuzzy surface loses
// nothing by interpolating it (with fur.vertex_light its smooth light too).
#include "shadow.glsl"
#ifdef FUR_VERTEX_LIGHT // fur.vertex_light: the light smooth across a shell, here
#include "lighting.glsl"
#include "fur_light.glsl"
#endif
#endif

layout(location = 0) in vec3 a_position;     // unit sphere point = its normal
layout(location = 3) in vec2 a_uv;           // position within the cube face, 0..1
layout(location = 6) in vec4 i_bend_height;  // xyz bend in fur depths (model space), w shell height 0..1
layout(location = 7) in vec4 i_color_fade;   // rgb base colour, a fade-in of this shell
layout(location = 8) in vec4 i_alpha;        // x: opacity exponent (reference shells / shells), z: 1 / shells (y, w unused)

uniform int u_face_vertices;   // vertices per cube face: face = gl_VertexID / this
uniform float u_core;          // core radius / radius
uniform float u_depth;         // fur depth / radius
uniform float u_max_bend;      // cap on |bend|
uniform float u_tremble;       // tip tremble at beat 1, in fur depths
uniform float u_max_inward;    // largest inward radial bend (shells stay nested)
#ifndef FUR_DEPTH_ONLY
#include "fur_light_lift.glsl"
#endif
#ifdef FUR_DEPTH_ONLY
uniform mat4 u_caster_view_projection; // the light's, for the shadow map
uniform float u_solid_height; // fur.shadow_solid: shells up to it cast solid (FUR_DEPTH_SOLID)
#endif

out vec3 v_hair_uvw;     // hair layout coordinate: uv and face layer
out float v_height;      // shell height, 0 root .. 1 longest tip
out vec3 v_world;
out vec3 v_normal;       // world surface normal under this point
out vec3 v_strand;       // world direction of the hair here
out vec3 v_color;
out float v_fade;
out float v_exponent;
out float v_slab;        // height of fur one shell stands for: 1 / shells
out float v_shadow;      // light reaching this shell vertex, 0..1
#ifdef FUR_VERTEX_LIGHT
out vec4 v_sky;          // fur_light() here (and v_shadow): sky, cosine;
out vec3 v_light;        // tl, th, rim
#endif

void main() {
    vec3 n = a_position;
    float h = i_bend_height.w;
    vec3 bend = fur_bend(n, i_bend_height.xyz, u_tremble, u_max_inward);
    vec3 offset = bend * (h * h);
    float radius = i_position_radius.w;
    vec3 model = n * (u_core + u_depth * h) + offset * u_depth;

    v_world = i_position_radius.xyz + rotate(i_orientation, model * radius);
    v_normal = rotate(i_orientation, n);
    v_strand = rotate(i_orientation, normalize(n + 2.0 * h * bend)); // d(model)/dh
    v_hair_uvw = vec3(a_uv, float(gl_VertexID / u_face_vertices));
    v_height = h;
    v_color = i_color_fade.rgb;
    v_fade = i_color_fade.a;
    v_exponent = i_alpha.x;
    v_slab = i_alpha.z;
#ifdef FUR_DEPTH_ONLY
    gl_Position = u_caster_view_projection * vec4(v_world, 1.0);
    v_shadow = 1.0;
#ifdef FUR_DEPTH_SOLID
    // fur.shadow_solid: only the outermost shell up to its height is drawn
    // (every other vertex outside the clip volume: unrasterised); those
    // inside it are hidden behind it from the light; those above it cast
    // nothing, or with fur.shadow_rims their rims (shaders/shadow_fur_rim.*).
    float solid = floor(u_solid_height / v_slab + 1e-3) * v_slab;
    if (abs(h - solid) > 0.5 * v_slab) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
#endif
#else
    v_shadow = fur_light_visibility(v_world, v_normal, h, radius);
#ifdef FUR_VERTEX_LIGHT
    FurLight light = fur_light(v_normal, v_strand, v_world, h, v_shadow);
    v_sky = vec4(light.sky, light.cosine);
    v_light = vec3(light.tl, light.th, light.rim);
#endif
    gl_Position = u_view_projection * vec4(v_world, 1.0);
#endif
}
