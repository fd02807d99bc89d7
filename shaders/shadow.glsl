// The shadow lookup every lit surface calls: light_visibility(world position,
// geometric world normal) is 1 where the directional light reaches the
// surface and 0 in full shadow, with a soft edge from the filter.
// Include after frame.glsl (it reads u_light_direction). The block and the
// sampler are wired by FrameUniforms::attach (render/shadow_receiver.h:
// block binding 1, texture unit 7) and filled by render/shadow_pass.cpp.
// Build receiving programs with shadow_receiver_defines() (SHADOW_PCF: the
// filter width, 0 without shadows): the kernel is compiled for it, because
// llvmpipe runs both sides of every branch and every loop to its longest
// lane, so a filter sized by a uniform costs as much as the widest one and
// shadows switched off by a uniform would still cost their lookup.
//
// Filter (`shadow.pcf` = k): the seed looked at the projected texel and its
// 8 neighbours and shaded by how many were in shadow. This is that idea
// without the blocks: the visibility of the nearest texels averaged over a
// k x k texel box centred on the projected point, border texels weighted by
// how much of them the box covers. Hardware depth comparison with bilinear
// filtering weighs two neighbouring texels per axis in one tap, so the box
// costs ceil((k+1)/2)^2 taps: k = 1 is one tap (2x2 PCF), k = 3 four, k = 5 nine.
#ifndef SHADOW_PCF
#define SHADOW_PCF 3 // the seed's 3x3
#endif

#if SHADOW_PCF == 0
vec3 shadow_coord(vec3 world_position, vec3 world_normal) { return vec3(0.0); }
vec2 shadow_slope(vec3 world_normal) { return vec2(0.0); }
float shadow_visibility(vec3 s, vec2 slope) { return 1.0; }
float light_visibility(vec3 world_position, vec3 world_normal) { return 1.0; }
#else
layout(std140) uniform Shadow {
    mat4 u_light_view_projection; // world -> light clip space of the fitted orthographic frustum
    vec4 u_shadow_map_info;       // x: 1 shadows on, 0 off this frame (everything lit); y: map
                                  // size in texels; z: 1 / size
    vec4 u_shadow_bias;           // x: normal offset in metres where the light grazes the surface
    vec4 u_shadow_slope_u;        // xyz: light right * window width / depth range (receiver-plane bias)
    vec4 u_shadow_slope_v;        // xyz: light up * window height / depth range
};
uniform sampler2DShadow u_shadow_map; // depth, compare LEQUAL, bilinear, border 1 (outside: lit)

const int kShadowWidth = SHADOW_PCF;       // filter box width in texels
const int kShadowPairs = SHADOW_PCF / 2 + 1; // bilinear taps per axis
const float kShadowMinCosine = 0.12; // receivers steeper than ~83 degrees to the light count as 83

// Weight of texel n (0..k) of the footprint along one axis; f is the first's.
vec2 shadow_texel_weight(int n, int k, vec2 f) {
    if (n == 0) return f;
    if (n == k) return 1.0 - f;
    return vec2(n < k ? 1.0 : 0.0);
}

// Where a receiver looks the map up: its light-space point (xy: map uv, z:
// depth), moved off the surface by the normal offset. Affine in the position
// for a fixed normal, so a flat receiver may compute it per vertex and
// interpolate it (room.vert): the same value, no per-pixel matrix.
vec3 shadow_coord(vec3 world_position, vec3 world_normal) {
    vec3 n = normalize(world_normal);
    float n_dot_l = clamp(dot(n, u_light_direction.xyz), 0.0, 1.0);
    // Normal offset: look the depth up a little off the surface, more where
    // the light grazes it (sin of the angle), none where it shines straight
    // down the normal, so flat floors keep exact contact shadows.
    vec3 p = world_position + n * (u_shadow_bias.x * sqrt(1.0 - n_dot_l * n_dot_l));
    return (u_light_view_projection * vec4(p, 1.0)).xyz * 0.5 + 0.5;
}

// Receiver-plane depth bias: the receiver's tangent plane, known from its
// normal, says how its depth changes across the map, so every tap of a wide
// kernel compares against the depth the receiver has under that tap rather
// than at the centre (no self-shadowing on sloped floors and walls). Exact
// for planes, first order on curved surfaces; no derivatives, so it may be
// called from any control flow (and per face: constant on a plane).
vec2 shadow_slope(vec3 world_normal) {
    vec3 n = normalize(world_normal);
    float n_dot_l = clamp(dot(n, u_light_direction.xyz), 0.0, 1.0);
    return vec2(dot(n, u_shadow_slope_u.xyz), dot(n, u_shadow_slope_v.xyz)) / max(n_dot_l, kShadowMinCosine);
}

// The filtered lookup at light-space point s with depth slope `slope`.
float shadow_visibility(vec3 s, vec2 slope) {
    if (u_shadow_map_info.x < 0.5) return 1.0;
    float depth = min(s.z, 1.0); // beyond the far plane: compare as the far plane
#if SHADOW_PCF == 1
    // One bilinear tap at the point itself: the box's two texels per axis
    // weigh exactly as bilinear filtering does, and the slope adds nothing.
    return texture(u_shadow_map, vec3(s.xy, depth));
#else
    const int k = kShadowWidth;
    float size = u_shadow_map_info.y, inv_size = u_shadow_map_info.z;
    vec2 lo = s.xy * size - 0.5 * float(k); // box start, texel units (texel i spans [i, i+1])
    vec2 first = floor(lo);
    vec2 f = 1.0 - (lo - first);
    // Per axis: pair m covers texels 2m and 2m+1; one bilinear tap at the
    // position that weighs them a : b, carrying weight a + b. Constant loop
    // bounds: the compiler unrolls them and keeps the taps in registers.
    vec2 tap[kShadowPairs], weight[kShadowPairs];
    for (int m = 0; m < kShadowPairs; ++m) {
        vec2 a = shadow_texel_weight(2 * m, k, f), b = shadow_texel_weight(2 * m + 1, k, f);
        vec2 total = a + b;
        vec2 t = vec2(total.x > 0.0 ? b.x / total.x : 0.0, total.y > 0.0 ? b.y / total.y : 0.0);
        tap[m] = (first + float(2 * m) + 0.5 + t) * inv_size;
        weight[m] = total;
    }
    float lit = 0.0;
    for (int j = 0; j < kShadowPairs; ++j)
        for (int i = 0; i < kShadowPairs; ++i) {
            vec2 uv = vec2(tap[i].x, tap[j].y);
            lit += weight[i].x * weight[j].y * texture(u_shadow_map, vec3(uv, depth + dot(slope, uv - s.xy)));
        }
    return lit / float(k * k);
#endif
}

float light_visibility(vec3 world_position, vec3 world_normal) {
    if (u_shadow_map_info.x < 0.5) return 1.0;
    return shadow_visibility(shadow_coord(world_position, world_normal), shadow_slope(world_normal));
}
#endif
