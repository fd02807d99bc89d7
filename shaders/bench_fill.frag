#version 330 core
// The simplest textured, blended fragment: one fetch, no lighting; the
// probe draws it with the fur's blend state (bench/fill_rate.h).
uniform sampler2D u_texture;
out vec4 o_color;

void main() { o_color = vec4(texture(u_texture, gl_FragCoord.xy / 64.0).rgb, 0.5); }
