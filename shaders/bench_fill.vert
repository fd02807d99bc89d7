#version 330 core
// The benchmark's fill-rate probe: one quad over the whole framebuffer from
// gl_VertexID alone (a triangle strip of four vertices, no attributes).
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    gl_Position = vec4(corner, 0.0, 1.0);
}
