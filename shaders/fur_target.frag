#version 330 core
// The reduced-resolution fur's two passes over the rectangles it covers
// (render/fur_target.h).
// FUR_REDUCE: the nearest scene depth under each low-resolution pixel.
// Otherwise: the depth-aware upsample of the premultiplied shells.
// The full-resolution depth: the scene's own, a copy, or (FUR_PACKED_DEPTH)
// read back as GL_UNSIGNED_INT_24_8 and converted as a depth texture's read.
#ifdef FUR_PACKED_DEPTH
uniform usampler2D u_scene_depth;
float scene_depth(ivec2 p) { return float(texelFetch(u_scene_depth, p, 0).r >> 8u) * uintBitsToFloat(0x33800001u); }
#else
uniform sampler2D u_scene_depth;
float scene_depth(ivec2 p) { return texelFetch(u_scene_depth, p, 0).r; }
#endif
uniform ivec2 u_depth_origin;    // its texel under the viewport's first pixel
uniform vec2 u_ratio;            // full-resolution pixels per low-resolution pixel
#include "frame.glsl"
#ifdef FUR_REDUCE
out vec4 o_near; // the nearest window depth, and its view distance
uniform int u_span;              // most full-resolution pixel centres under a low-resolution pixel, per axis
uniform ivec2 u_last;            // the viewport's last full-resolution pixel
void main() {
    // The full-resolution pixels whose centres it covers (at 0.5 and 0.71
    // of the size 2 x 2: each depth read is a large share of this pass).
    ivec2 low = ivec2(gl_FragCoord.xy);
    ivec2 first = ivec2(ceil(vec2(low) * u_ratio - 0.5));
    ivec2 last = clamp(ivec2(ceil(vec2(low + 1) * u_ratio - 0.5)) - 1, first, u_last);
    float nearest = 1.0;
    for (int y = 0; y < u_span; ++y)
        for (int x = 0; x < u_span; ++x) {
            ivec2 p = min(first + ivec2(x, y), last);
            nearest = min(nearest, scene_depth(u_depth_origin + p));
        }
    o_near = vec4(nearest, view_distance(nearest), 0.0, 0.0);
#ifdef FUR_REDUCE_DEPTH // the shells' depth test
    gl_FragDepth = nearest;
#endif
}
#else
uniform sampler2D u_fur;       // premultiplied colour, coverage in alpha
uniform sampler2D u_fur_near;  // what the shells were tested against: its view distance in g
out vec4 o_color;

// Surfaces within this share of their distance are one (a sloped floor seen
// through two pixels); fur behind a core lies a fur depth or more behind it.
const float kSameSurface = 0.02;

uniform vec2 u_origin;         // the viewport's first pixel in the framebuffer

void main() {
    ivec2 size = textureSize(u_fur, 0);
    vec2 pixel = gl_FragCoord.xy - u_origin;
    float here = view_distance(scene_depth(u_depth_origin + ivec2(pixel))) * (1.0 + kSameSurface);
    vec2 low = pixel / u_ratio - 0.5; // in low-resolution texel centres
    ivec2 base = ivec2(floor(low));
    vec2 f = low - vec2(base);
    vec4 sum = vec4(0.0);
    float weight = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 o = ivec2(i & 1, i >> 1);
        ivec2 p = clamp(base + o, ivec2(0), size - 1);
        vec2 w2 = mix(1.0 - f, f, vec2(o));
        float w = w2.x * w2.y;
        // Fur tested against a surface nearer than (or level with) this
        // pixel's lies in front of it; fur tested against one behind it may
        // be what this pixel's nearer surface hides.
        if (texelFetch(u_fur_near, p, 0).g > here) w = 0.0;
        sum += texelFetch(u_fur, p, 0) * w;
        weight += w;
    }
    if (weight <= 0.0) discard;
    o_color = sum / weight;
    if (o_color.a < 1.0 / 255.0) discard;
}
#endif
