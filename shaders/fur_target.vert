#version 330 core
// The rectangles the reduced fur covers (render/fur_target.h), as triangles
// in the target's pixels.
layout(location = 0) in vec2 a_pixel;
uniform vec2 u_size; // the viewport's size in pixels

void main() { gl_Position = vec4(a_pixel / u_size * 2.0 - 1.0, 0.0, 1.0); }
