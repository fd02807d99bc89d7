#version 330 core
// The ray-marched coat's proxy (render/fur_march.h): an instance is one
// tribble, eight vertices an octagon facing the eye that covers the projected
// bound of every shell (core + fur + its bend and tremble), placed at the
// bound's nearest point so the depth test against the scene stays
// conservative. shaders/fur_march.frag walks the shells behind each pixel.
#include "frame.glsl"
#include "instance.glsl"

layout(location = 6) in vec4 i_bend_height;  // xyz bend in fur depths (model space), w the shell count (real)
layout(location = 7) in vec4 i_color_fade;   // rgb coat colour
layout(location = 8) in vec4 i_alpha;        // x opacity exponent (reference shells / shells)

uniform float u_core;    // core radius / radius
uniform float u_depth;   // fur depth / radius
uniform float u_tremble; // tip tremble at beat 1, in fur depths

flat out vec4 v_position_radius;
flat out vec4 v_orientation;
flat out vec4 v_bend_count;
flat out vec3 v_color;
flat out float v_exponent;
out vec3 v_world; // the quad's point: the view ray runs from the eye through it

void main() {
    float radius = i_position_radius.w;
    // A shell point is n (core + depth h) + bend' h^2 depth, and the bend
    // with its tremble (at most sqrt(2) tremble times the beat) and clamp
    // never grows past |bend| + 1.42 tremble beat (shaders/fur_bend.glsl).
    float reach = length(i_bend_height.xyz) + 1.42 * u_tremble * u_time_beat.y;
    float bound = radius * (u_core + u_depth * (1.0 + reach)) * 1.01;
    vec3 to = i_position_radius.xyz - u_eye.xyz;
    float d = length(to);
    vec3 w = to / d;
    float near = u_projection[3][2] / (u_projection[2][2] - 1.0);
    float q = max(d - bound, near * 1.05);
    // The bound's silhouette cone, sin = bound / d, cut at distance q, inside
    // an octagon (a strip zig-zagging across it); an eye inside the bound
    // gets one past the screen's edges.
    float half_size = d > bound * 1.001 ? q * bound / sqrt(d * d - bound * bound) : q * 1e3;
    vec3 helper = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 a = normalize(cross(helper, w)), b = cross(w, a);
    int k = gl_VertexID == 0 ? 0 : ((gl_VertexID & 1) == 1 ? (gl_VertexID + 1) / 2 : 8 - gl_VertexID / 2);
    float angle = 0.78539816 * float(k) + 0.39269908;
    vec2 corner = vec2(cos(angle), sin(angle)) * 1.0823922; // 1 / cos(22.5 degrees)
    v_world = u_eye.xyz + w * q + (a * corner.x + b * corner.y) * half_size;
    gl_Position = u_view_projection * vec4(v_world, 1.0);

    v_position_radius = i_position_radius;
    v_orientation = i_orientation;
    v_bend_count = i_bend_height;
    v_color = i_color_fade.rgb;
    v_exponent = i_alpha.x;
}
