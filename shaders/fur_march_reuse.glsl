// FUR_MARCH_REUSE (fur.march_reuse_texels, render/fur_march.h): how many
// consecutive shells of the march may share one hair read, the texel read at
// the group's first (outermost) crossing. Its bound: the root direction
// under the group's last crossing lies within FUR_MARCH_REUSE texels of the
// read's, texels of the mip level the read takes. Worked out for a whole
// 8x8-pixel tile from its centre ray and the tile's reach, so every lane of
// llvmpipe's 8-pixel block (and of a quad, for the screen derivatives) walks
// the same groups: a loop runs for the block's longest lane.
// Needs frame.glsl, fur_shading.glsl (u_core, u_depth), u_hair, u_tremble.

uniform vec4 u_viewport; // x, y, width, height of the target being drawn, pixels

const float kReuseTile = 8.0;      // pixels a side of a tile sharing one group size
const int kReuseMaxGroup = 8;      // most shells one read serves
const float kUvPerRadian = 0.862;  // the layout's largest scale (a face's edge, across it)

// The world ray through the centre of this pixel's tile: the same bits in
// every lane of the tile (no derivative, no interpolated input).
vec3 reuse_tile_ray() {
    vec2 centre = (floor(gl_FragCoord.xy / kReuseTile) + 0.5) * kReuseTile;
    vec2 ndc = (centre - u_viewport.xy) / u_viewport.zw * 2.0 - 1.0;
    vec3 view = vec3((ndc.x + u_projection[2][0]) / u_projection[0][0],
                     (ndc.y + u_projection[2][1]) / u_projection[1][1], -1.0);
    return normalize(transpose(mat3(u_view)) * view);
}

// Shells per hair read for this pixel's tile (1: every crossing reads).
// o: the eye, d_tile: the tile's centre ray, both in model space (radius 1);
// axis: that ray's cosine to the view's axis; bend: the tribble's (fur
// depths); count: its shells. A root direction
// moves per unit of height by at most depth (tan(a) (1 + 2|B|) + 2|B|) / R
// (a the ray's angle to the normal, B the bend with the tremble's reach,
// R the radius), taken at the core, where the ray is most oblique; a texel of
// the level read is at least the nearest pixel's footprint on the coat (or
// one level-0 texel).
int reuse_group(vec3 o, vec3 d_tile, float axis, vec3 bend, float count, float lod_scale, float bound) {
    float eye = length(o), outer = u_core + u_depth;
    // The tile's corners are within sqrt(2)/2 tile of its centre ray.
    float pixel = 2.0 / (u_projection[1][1] * u_viewport.w); // a pixel's angle at the view's centre
    float reach = length(bend) + 1.42 * u_tremble * u_time_beat.y;
    float offset = length(cross(o, d_tile)) + eye * pixel * (0.71 * kReuseTile) + reach * u_depth;
    float sine = offset / u_core;
    if (sine > 0.97 || dot(o, d_tile) > 0.0) return 1; // grazing the core, or looking away
    float tangent = sine * inversesqrt(1.0 - sine * sine);
    // The tremble turns with the root (its phase: ~11 radians per radian).
    float wobble = 1.0 + 11.0 * u_tremble * u_time_beat.y * u_depth;
    float moved = u_depth * (tangent * (1.0 + 2.0 * reach) + 2.0 * reach) * wobble / (u_core * count);
    // The pixel's angle shrinks as cos^2 off the view's axis; its footprint
    // on the coat is smallest facing the eye at the coat's nearest point.
    float footprint = pixel * axis * axis * max(eye - outer, 0.0) / outer * lod_scale;
    float texel = max(footprint, 1.0 / (float(textureSize(u_hair, 0).x) * kUvPerRadian));
    return clamp(1 + int(bound * texel / max(moved, 1e-6)), 1, kReuseMaxGroup);
}
