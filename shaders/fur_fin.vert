#version 330 core
// Fins (render/fin_pass.h): a quad on each shell-grid edge, standing from the
// core to the tips and bent like the shells (fur.vert), feeding fur.frag the
// same inputs. Only fins near the silhouette are drawn: the others collapse
// to a point outside the view, so they cost a vertex each and no fragments.
// A fin is as opaque as it is close to the silhouette and as it faces the
// eye (Lengyel et al. 2001: fins seen edge-on fade out).
#include "frame.glsl"
#include "instance.glsl"
#include "shadow.glsl"
#include "fur_bend.glsl"

layout(location = 0) in vec3 a_position;     // edge end on the unit sphere = its normal
layout(location = 1) in vec3 a_normal;       // the fin's normal
layout(location = 2) in vec4 a_tangent;      // xyz surface normal at the edge's middle, w strip layer
layout(location = 3) in vec2 a_uv;           // x along the grid line (0..1 of the face), y height 0..1
layout(location = 6) in vec4 i_bend_height;  // xyz bend in fur depths (model space)
layout(location = 7) in vec4 i_color_fade;   // rgb base colour
layout(location = 8) in vec4 i_alpha;        // z: 1 / shells

uniform int u_face_vertices;      // vertices per cube face: face = gl_VertexID / this
uniform int u_subdivisions;       // grid lines per face - 1 (fur/fin_mesh.h)
uniform float u_core;             // core radius / radius
uniform float u_depth;            // fur depth / radius
uniform float u_tremble;          // tip tremble at beat 1, in fur depths
uniform float u_max_inward;       // largest inward radial bend
uniform float u_fin_strength;     // fur.fins
uniform float u_silhouette_cosine; // fins with |n.v| above this are not drawn
#include "fur_light_lift.glsl"

out vec3 v_hair_uvw;
out float v_height;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_strand;
out vec3 v_color;
out float v_fade;       // the fin's opacity
out float v_exponent;
out float v_slab;
out float v_shadow;
out vec3 v_fin_uvw;     // side-view texture: along the line, height, strip

void main() {
    vec3 n = a_position;
    float h = a_uv.y;
    float radius = i_position_radius.w;
    vec3 bend = fur_bend(n, i_bend_height.xyz, u_tremble, u_max_inward);
    vec3 model = n * (u_core + u_depth * h) + bend * (h * h) * u_depth;
    v_world = i_position_radius.xyz + rotate(i_orientation, model * radius);
    v_normal = rotate(i_orientation, n);
    v_strand = rotate(i_orientation, normalize(n + 2.0 * h * bend));

    // Where on the face this corner is, for the self-shadow march's layout lookups.
    int strip = int(a_tangent.w + 0.5);
    int lines = u_subdivisions + 1;
    float across = float(strip % lines) / float(u_subdivisions);
    vec2 st = (strip / lines) % 2 == 0 ? vec2(a_uv.x, across) : vec2(across, a_uv.x);
    v_hair_uvw = vec3(st, float(gl_VertexID / u_face_vertices));
    v_fin_uvw = vec3(a_uv, a_tangent.w);
    v_height = h;
    v_color = i_color_fade.rgb;
    v_exponent = 1.0;
    v_slab = i_alpha.z;

    // The same for all four corners: from the edge's middle.
    vec3 middle = rotate(i_orientation, a_tangent.xyz);
    vec3 eye = normalize(u_eye.xyz - (i_position_radius.xyz + middle * radius * u_core));
    float silhouette = abs(dot(middle, eye));
    float facing = abs(dot(rotate(i_orientation, a_normal), eye));
    v_fade = u_fin_strength * facing * (1.0 - smoothstep(0.0, u_silhouette_cosine, silhouette));

    v_shadow = fur_light_visibility(v_world, v_normal, h, radius);
    gl_Position = silhouette < u_silhouette_cosine ? u_view_projection * vec4(v_world, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
}
