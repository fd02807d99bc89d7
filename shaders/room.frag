#version 330 core
// Floor and walls: a soft tile pattern (floor) and plaster (walls), lit per pixel.
#include "frame.glsl"
#include "lighting.glsl"

in vec3 v_world;
in vec3 v_normal;
in vec2 v_uv;
out vec4 o_color;

void main() {
    vec3 n = normalize(v_normal);
    bool floor_face = n.y > 0.5 && v_world.y < 0.01;
    // Tile grout: a thin line every metre, widened by the pixel footprint so it
    // fades instead of flickering in the distance.
    vec2 cell = abs(fract(v_uv) - 0.5);
    vec2 width = fwidth(v_uv) * 1.5 + 0.01;
    float grout = max(smoothstep(0.5 - width.x, 0.5, cell.x), smoothstep(0.5 - width.y, 0.5, cell.y));
    vec3 tile = vec3(0.55, 0.50, 0.44), grout_color = vec3(0.30, 0.28, 0.25);
    vec3 albedo = floor_face ? mix(tile, grout_color, grout) : vec3(0.62, 0.60, 0.66);
    vec3 color = shade_blinn_phong(albedo, n, v_world, floor_face ? 0.25 : 0.08, floor_face ? 40.0 : 12.0, 1.0);
    o_color = vec4(encode_display(color), 1.0);
}
