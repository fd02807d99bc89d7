#version 330 core
// The reduced-resolution fur's two full-viewport passes (render/fur_target.h).
// FUR_REDUCE: the nearest scene depth under each low-resolution pixel.
// Otherwise: the depth-aware upsample of the premultiplied shells.
uniform sampler2D u_scene_depth; // full resolution
uniform vec2 u_ratio;            // full-resolution pixels per low-resolution pixel
#ifdef FUR_REDUCE
void main() {
    ivec2 size = textureSize(u_scene_depth, 0);
    ivec2 low = ivec2(gl_FragCoord.xy);
    ivec2 first = ivec2(floor(vec2(low) * u_ratio));
    ivec2 last = min(ivec2(ceil(vec2(low + 1) * u_ratio)) - 1, size - 1);
    float nearest = 1.0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            ivec2 p = min(first + ivec2(x, y), last);
            nearest = min(nearest, texelFetch(u_scene_depth, p, 0).r);
        }
    gl_FragDepth = nearest;
}
#else
#include "frame.glsl"
uniform sampler2D u_fur;       // premultiplied colour, coverage in alpha
uniform sampler2D u_fur_depth; // what the shells were tested against
out vec4 o_color;

// Surfaces within this share of their distance are one (a sloped floor seen
// through two pixels); fur behind a core lies a fur depth or more behind it.
const float kSameSurface = 0.02;

void main() {
    ivec2 size = textureSize(u_fur, 0);
    float here = view_distance(texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r) * (1.0 + kSameSurface);
    vec2 low = gl_FragCoord.xy / u_ratio - 0.5; // in low-resolution texel centres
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
        if (view_distance(texelFetch(u_fur_depth, p, 0).r) > here) w = 0.0;
        sum += texelFetch(u_fur, p, 0) * w;
        weight += w;
    }
    if (weight <= 0.0) discard;
    o_color = sum / weight;
    if (o_color.a < 1.0 / 255.0) discard;
}
#endif
