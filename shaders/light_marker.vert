#version 330 core
// The light's marker: a camera-facing quad around where the light "is",
// built from gl_VertexID (no vertex buffer).
#include "frame.glsl"

uniform vec4 u_marker; // xyz: world position, w: radius of the glow in metres

out vec2 v_offset; // -1..1 across the quad

void main() {
    vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 2.0 - 1.0;
    // Camera right and up are the view matrix's first two rows.
    vec3 right = vec3(u_view[0][0], u_view[1][0], u_view[2][0]);
    vec3 up = vec3(u_view[0][1], u_view[1][1], u_view[2][1]);
    v_offset = corner;
    gl_Position = u_view_projection * vec4(u_marker.xyz + (right * corner.x + up * corner.y) * u_marker.w, 1.0);
}
