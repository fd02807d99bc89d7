#version 330 core
// The sky: one triangle covering the screen at the far plane, drawn after the
// opaque passes so only pixels nothing else covered are shaded.
#include "frame.glsl"

out vec3 v_direction; // world-space view ray (not normalised)

void main() {
    vec2 ndc = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    mat4 inverse_vp = inverse(u_view_projection);
    vec4 far_point = inverse_vp * vec4(ndc, 1.0, 1.0);
    v_direction = far_point.xyz / far_point.w - u_eye.xyz;
    gl_Position = vec4(ndc, 1.0, 1.0); // depth 1: behind everything drawn
}
