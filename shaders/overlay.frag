#version 330 core
// The overlay: flat colour with alpha (panels are translucent, text opaque).
in vec4 v_color;
out vec4 o_color;

void main() { o_color = v_color; }
