#version 330 core
// The overlay: coloured quads in screen pixels, origin top-left, y down.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_color; // display (sRGB) values: drawn as they are

uniform vec2 u_pixel_to_ndc; // 2 / framebuffer size

out vec4 v_color;

void main() {
    v_color = a_color;
    gl_Position = vec4(a_position.x * u_pixel_to_ndc.x - 1.0, 1.0 - a_position.y * u_pixel_to_ndc.y, 0.0, 1.0);
}
