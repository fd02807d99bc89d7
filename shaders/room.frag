#version 330 core
// Floor and walls, normal-mapped with the sine relief (material/sine_relief.h)
// and lit per pixel under the shadow-mapped light. Built twice (RoomPass): with
// ROOM_FLOOR for the floor's top, one relief tile per metre, and without it
// for the rest, the walls' staggered bricks; so neither pays for the other's
// material (llvmpipe runs both sides of every branch). ROOM_LIGHT says how
// the faces drawn meet the light, so that only those a shadow can reach pay
// for the lookup: 0 turned away from it (no direct light at all), 1 toward
// it where no caster's shadow reaches, 2 toward it, shadow looked up.
#ifndef ROOM_LIGHT
#define ROOM_LIGHT 2
#endif
#include "frame.glsl"
#include "lighting.glsl"
#include "shadow.glsl"

in vec3 v_world;
in vec2 v_uv;
in vec3 v_shadow;
flat in vec3 v_normal;
flat in vec3 v_tangent;
flat in vec3 v_bitangent;
flat in vec4 v_face; // room.vert
out vec4 o_color;

// rgb: tangent-space normal, a: height / max height; mipmapped. On the walls
// two brick courses, the second shifted by half a brick, so the relief
// coordinates run on across the courses and the mip level comes from them.
uniform sampler2D u_relief;

float hash(vec2 cell) { return fract(sin(dot(cell, vec2(127.1, 311.7))) * 43758.5453); }

#ifdef ROOM_FLOOR
// Warm stone tiles with grout in the grooves.
const vec2 kScale = vec2(1.0); // relief periods per metre
const float kDepth = 1.0;      // relief depth relative to the map's
const vec2 kCellSalt = vec2(0.0);
const vec3 kGrout = vec3(0.24, 0.22, 0.20), kTileA = vec3(0.52, 0.45, 0.38), kTileB = vec3(0.62, 0.55, 0.46);
const float kShininess = 60.0;
vec2 relief_coord(vec2 uv) { return uv; }
vec2 material_cell(vec2 uv) { return floor(uv); }
float material_specular(float height) { return 0.35 * smoothstep(0.3, 0.7, height); }
#else
// Pale bricks: courses along v, half a brick's stagger between them.
const vec2 kScale = vec2(2.0, 4.0);
const float kDepth = 0.6;
const vec2 kCellSalt = vec2(37.0, 11.0);
const vec3 kGrout = vec3(0.36, 0.34, 0.33), kTileA = vec3(0.66, 0.60, 0.56), kTileB = vec3(0.74, 0.69, 0.64);
const float kShininess = 16.0;
vec2 relief_coord(vec2 uv) { return vec2(uv.x, 0.5 * uv.y); } // the map holds two courses
vec2 material_cell(vec2 uv) {
    float course = floor(uv.y);
    return vec2(floor(uv.x + 0.5 * mod(course, 2.0)), course);
}
float material_specular(float height) { return 0.08; }
#endif

void main() {
    vec2 uv = v_uv * kScale;
    vec4 relief = texture(u_relief, relief_coord(uv));

    // The stored normal is for slopes per uv unit; stretch it to slopes per
    // metre of this surface (bricks are smaller, so steeper) and its depth.
    // The face's frame is orthonormal, so the turned normal stays unit.
    vec3 t_map = relief.rgb * 2.0 - 1.0;
    // < 1 where the mip level averaged bumps away; 8-bit texels and their
    // filtering can make it ~2% over 1, past Toksvig's pole (k / (k - 1)).
    float filtered_length = min(length(t_map), 1.0);
    vec3 n_ts = normalize(vec3(t_map.xy * kScale * kDepth, max(t_map.z, 1e-3)));
    vec3 n = v_tangent * n_ts.x + v_bitangent * n_ts.y + v_normal * n_ts.z;

    float height = relief.a;
    vec3 tile = mix(kTileA, kTileB, hash(material_cell(uv) + kCellSalt));
    vec3 albedo = mix(kGrout, tile, smoothstep(0.15, 0.5, height));
    // Toksvig: where mipmapping shortened the averaged normal the bumps are
    // below a pixel, so widen the highlight instead of letting it sparkle.
    float toksvig = filtered_length / mix(kShininess, 1.0, filtered_length);
    float specular = material_specular(height) * (1.0 + toksvig * kShininess) / (1.0 + kShininess);
    float shininess = kShininess * toksvig;

    // Light only on faces toward it (room.vert); grooves get less sky (the
    // relief's height as a cavity term).
    float facing = v_face.y;
#if ROOM_LIGHT == 0
    float lit = 0.0;
#elif ROOM_LIGHT == 1
    float lit = facing;
#else
    float lit = shadow_visibility(v_shadow, v_face.zw) * facing;
#endif
    vec3 color = shade_blinn_phong(albedo * mix(0.7, 1.0, height), n, v_world, specular, shininess, lit);
    o_color = vec4(encode_display(color), 1.0);
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
#if ROOM_LIGHT == 2
    o_color = vec4(vec3(facing > 0.0 ? shadow_visibility(v_shadow, v_face.zw) : 1.0), 1.0);
#else
    o_color = vec4(1.0); // nothing shades these faces
#endif
#endif
}
