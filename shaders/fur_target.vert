#version 330 core
// One triangle over the whole viewport (render/fur_target.h).
void main() {
    vec2 ndc = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(ndc, 0.0, 1.0);
}
