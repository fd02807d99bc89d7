#version 330 core
// Floor and walls, normal-mapped with the sine relief (material/sine_relief.h)
// and lit per pixel under the shadow-mapped light. The floor is one relief
// tile per metre; the walls use the same map as staggered bricks.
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

uniform sampler2D u_relief;  // rgb: tangent-space normal, a: height / max height; mipmapped

// Brick courses on the walls: periods per metre along u and v, relief depth
// relative to the floor's.
const vec2 kBrickScale = vec2(2.0, 4.0);
const float kBrickDepth = 0.6;

float hash(vec2 cell) { return fract(sin(dot(cell, vec2(127.1, 311.7))) * 43758.5453); }

void main() {
    vec3 n_geo = v_normal;
    bool floor_face = v_face.x > 0.5;

    // Relief coordinates: metres on the floor, staggered bricks on the walls.
    // Derivatives come from the unstaggered coordinates, so the half-brick
    // jump between courses does not throw the mip level off.
    vec2 scale = floor_face ? vec2(1.0) : kBrickScale;
    vec2 uv = v_uv * scale;
    vec2 cell = floor(uv);
    if (!floor_face) uv.x += 0.5 * mod(cell.y, 2.0);
    cell = floor(uv);
    vec4 relief = textureGrad(u_relief, uv, dFdx(v_uv * scale), dFdy(v_uv * scale));

    // The stored normal is for slopes per uv unit; stretch it to slopes per
    // metre of this surface (bricks are smaller, so steeper) and its depth.
    vec3 t_map = relief.rgb * 2.0 - 1.0;
    float filtered_length = length(t_map); // < 1 where the mip level averaged bumps away
    float depth = floor_face ? 1.0 : kBrickDepth;
    vec3 n_ts = normalize(vec3(t_map.xy * scale * depth, max(t_map.z, 1e-3)));
    vec3 n = normalize(v_tangent * n_ts.x + v_bitangent * n_ts.y + n_geo * n_ts.z);

    // Materials: warm stone tiles with grout in the grooves; pale bricks.
    float height = relief.a;
    float variation = hash(cell + (floor_face ? vec2(0.0) : vec2(37.0, 11.0)));
    vec3 albedo;
    float specular, shininess;
    if (floor_face) {
        vec3 tile = mix(vec3(0.52, 0.45, 0.38), vec3(0.62, 0.55, 0.46), variation);
        albedo = mix(vec3(0.24, 0.22, 0.20), tile, smoothstep(0.15, 0.5, height));
        specular = 0.35 * smoothstep(0.3, 0.7, height);
        shininess = 60.0;
    } else {
        vec3 brick = mix(vec3(0.66, 0.60, 0.56), vec3(0.74, 0.69, 0.64), variation);
        albedo = mix(vec3(0.36, 0.34, 0.33), brick, smoothstep(0.15, 0.5, height));
        specular = 0.08;
        shininess = 16.0;
    }
    // Toksvig: where mipmapping shortened the averaged normal the bumps are
    // below a pixel, so widen the highlight instead of letting it sparkle.
    float toksvig = filtered_length / mix(shininess, 1.0, filtered_length);
    specular *= (1.0 + toksvig * shininess) / (1.0 + shininess);
    shininess *= toksvig;

    // Light only on faces toward it (room.vert); grooves get less sky (the
    // relief's height as a cavity term).
    float facing = v_face.y;
    float lit = facing > 0.0 ? shadow_visibility(v_shadow, v_face.zw) * facing : 0.0;
    vec3 color = shade_blinn_phong(albedo * mix(0.7, 1.0, height), n, v_world, specular, shininess, lit);
    o_color = vec4(encode_display(color), 1.0);
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
    o_color = vec4(vec3(facing > 0.0 ? shadow_visibility(v_shadow, v_face.zw) : 1.0), 1.0);
#endif
}
