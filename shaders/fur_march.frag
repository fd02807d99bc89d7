#version 330 core
// The ray-marched coat (render/fur_march.h): this pixel's view ray crosses
// the shells a shell pass would draw, outermost first. At each crossing the
// bend is undone to find the hair under it, read with the shells' own
// functions (fur_hair.glsl), and composited front to back in display values
// as the shells blend; samples behind the scene's depth are hidden as the
// depth test hides shell fragments. FUR_MARCH_EXACT lights every sample
// as a shell fragment (fur_shade, shadow lookup and all); otherwise one
// shadow lookup and the smooth light terms at three heights serve the whole
// pixel (fur_march_light.glsl) and each sample pays only for its hair;
// FUR_MARCH_PIXEL_LIGHT lights the hair once, as a shell fragment at the
// samples' coverage-weighted mean, and FUR_MARCH_PIXEL_TREMBLE takes the
// outermost crossing's tremble for every sample (FUR_MARCH_FAST_TREMBLE:
// with cheaper sines). FUR_MARCH_SCREEN_LOD takes the hair's mip
// level from the quad's screen derivatives of its layout coordinate instead
// of working each sample's out from the ray's. FUR_STILL draws a frame
// without a beat: no tremble, no stretch.
#include "frame.glsl"
#include "quaternion.glsl"
#include "fur_bend.glsl"
#include "fur_hair.glsl"
#include "lighting.glsl"
#include "shadow.glsl"

uniform sampler2DArray u_hair;
uniform sampler2D u_scene_depth; // in this target's pixels
uniform float u_hair_lod_bias;   // < 0 at reduced resolution (fur.scale_sharpen)
uniform float u_tremble;         // tip tremble at beat 1, in fur depths
uniform float u_max_inward;      // largest inward radial bend

vec3 v_normal; // the sample's, for fur_shading.glsl's marched self-shadow (not a varying here)
#include "fur_shading.glsl"
#include "fur_light_lift.glsl"
#include "fur_march_geometry.glsl"

flat in vec4 v_position_radius;
flat in vec4 v_orientation;
flat in vec4 v_bend_count; // xyz bend in fur depths (model space), w shell count
flat in vec3 v_color;
flat in float v_exponent;
in vec3 v_world;
out vec4 o_color;

const float kOpaque = 0.998; // past this the shells further in change nothing visible

// FUR_MARCH_PIXEL_LIGHT: the samples' sums weighted by their shares of the
// composite, lit once at their mean.
struct MeanSample {
    float h, t;
    vec4 hair;
    vec3 n, b;
};

// Where the ray o + t d (model space, radius 1) crosses the shell at height h:
// t, the crossing's point p about the bend point and its direction n. The
// shell is n (core + depth h) + b(n) h^2 depth (fur_bend.glsl), and as the
// tremble is tangential and the inward clamp radial, that is the surface at
// radius core + depth h + clamp(n) h^2 depth about the point bend h^2 depth,
// each of its points slid along it by the tremble. Its crossing: spheres
// about that point, from the largest the clamp makes, at the radius under
// the last crossing (two steps). A bend no longer than the clamp's reach
// never meets it: every sphere is the first (radius r), and the steps are
// skipped. Their count is the tribble's, and llvmpipe skips a loop no lane
// enters, where an `if` would run under lane masks (FUR_MARCH_NO_SKIPS:
// always two steps, fur.march_skips=0).
bool shell_point(vec3 o, vec3 d, float h, out float t, out vec3 p, out vec3 n) {
    float k = h * h * u_depth, r = u_core + u_depth * h;
    vec3 bend = v_bend_count.xyz;
    vec3 oc = o - bend * k;
    float radius = r + k * max(length(bend) - u_max_inward, 0.0);
#ifdef FUR_MARCH_NO_SKIPS
    int steps = 2;
#else
    int steps = length(bend) > u_max_inward ? 2 : 0;
#endif
    for (int j = 0; j < steps; ++j) {
        if (!sphere_near_hit(oc, d, radius, t)) return false;
        n = normalize(oc + t * d);
        radius = r + k * max(-u_max_inward - dot(bend, n), 0.0);
    }
    if (!sphere_near_hit(oc, d, radius, t)) return false;
    p = oc + t * d;
    n = normalize(p);
    return true;
}

// The tremble at the crossing of direction n (fur_bend.glsl), in fur depths.
// FUR_STILL: the frame has no beat, so no tremble (render/fur_march.h).
// FUR_MARCH_FAST_TREMBLE: tremble_direction() with its sines in turns by
// sin_turns() (fur_hair.glsl, within 0.0011) and the tangent cross(helper, n)
// written out.
vec3 tremble_at(vec3 n) {
#if defined(FUR_STILL)
    return vec3(0.0);
#elif defined(FUR_MARCH_FAST_TREMBLE)
    vec3 c = abs(n.y) < 0.9 ? vec3(n.z, 0.0, -n.x) : vec3(0.0, -n.z, n.y);
    vec3 t1 = c * inversesqrt(dot(c, c)), t2 = cross(n, t1);
    float phase = n.x * 0.9 + n.y * 1.3 + n.z * 0.7, turns = u_time_beat.x * (1.0 / 6.2831853);
    vec3 direction = t1 * sin_turns(turns * 23.0 + phase) + t2 * sin_turns(turns * 17.0 + phase * 1.3 + 0.25);
    return direction * (u_tremble * u_time_beat.y);
#else
    return tremble_direction(n, u_time_beat.x) * (u_tremble * u_time_beat.y);
#endif
}

// The root direction n under crossing point p of height h, one fixed-point
// step back along `tremble`, and its bend b there: fur_bend(n) with the
// tremble from the point above, the same to first order. FUR_STILL: p's
// own direction, worked out again from p (not shell_point's n) so that
// lanes which left the loop hold what they hold with the tremble, for the
// quad's screen derivatives (FUR_MARCH_SCREEN_LOD): the same image.
void shell_root(vec3 p, float h, vec3 tremble, out vec3 n, out vec3 b) {
#ifndef FUR_STILL
    n = normalize(p - tremble * (h * h * u_depth));
#else
    n = normalize(p);
#endif
    b = v_bend_count.xyz + tremble;
    b += n * max(-u_max_inward - dot(b, n), 0.0);
}

// The crossing of height h: t, the root n under it and its bend b.
bool shell_crossing(vec3 o, vec3 d, float h, out float t, out vec3 n, out vec3 b) {
    vec3 p;
    if (!shell_point(o, d, h, t, p, n)) return false;
    shell_root(p, h, tremble_at(n), n, b);
    return true;
}

// Lit once per pixel, the samples' mean is lit as a shell fragment there:
// one light for one point, no smooth terms to interpolate.
#if defined(FUR_MARCH_EXACT) || defined(FUR_MARCH_PIXEL_LIGHT)
#define FUR_MARCH_LIT_AS_SHELL 1
#endif

#ifndef FUR_MARCH_LIT_AS_SHELL
#include "fur_march_light.glsl"
#else
// A sample lit exactly as a shell fragment there (fur.frag, fur.vert).
vec3 shade_sample(vec4 hair, vec3 uvw, float h, vec3 p, vec3 n, vec3 b) {
    vec4 q = v_orientation;
    vec3 world = v_position_radius.xyz + rotate(q, p * v_position_radius.w);
    v_normal = rotate(q, n);
    vec3 strand = rotate(q, normalize(n + 2.0 * h * b));
    float shadow = fur_light_visibility(world, v_normal, h, v_position_radius.w);
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
    return vec3(shadow);
#endif
    return encode_display(fur_shade(v_color, hair, uvw, h, v_normal, strand, world, shadow));
}
#endif

void main() {
    vec3 ray = normalize(v_world - u_eye.xyz);
    vec3 ray_x = dFdx(ray), ray_y = dFdy(ray); // before any branch: the whole quad is on the proxy
    float radius = v_position_radius.w;
    vec4 q = v_orientation;
    vec3 o = rotate_inverse(q, u_eye.xyz - v_position_radius.xyz) / radius;
    vec3 d = rotate_inverse(q, ray), d_x = rotate_inverse(q, ray_x), d_y = rotate_inverse(q, ray_y);
    vec3 forward = -vec3(u_view[0][2], u_view[1][2], u_view[2][2]);
    // The scene's surface under this pixel, in model units along the ray.
    float scene = view_distance(texelFetch(u_scene_depth, ivec2(gl_FragCoord.xy), 0).r) / (dot(ray, forward) * radius);
    float lod_scale = exp2(u_hair_lod_bias);
    float count = v_bend_count.w;
    int shells = int(count + 0.999); // shell_instances()
    vec3 tremble; // FUR_MARCH_PIXEL_TREMBLE: the outermost crossing's for every sample
    {
        float t;
        vec3 n, b, p;
        float top = float(shells) / count;
        if (!shell_point(o, d, top, t, p, n) || t > scene) discard; // outside the coat, or hidden
        tremble = tremble_at(n);
        shell_root(p, top, tremble, n, b);
#ifndef FUR_MARCH_LIT_AS_SHELL
        light_coat(o, d, scene, top, o + t * d, n, b);
#endif
    }
    vec4 sum = vec4(0.0);
    MeanSample mean = MeanSample(0.0, 0.0, vec4(0.0), vec3(0.0), vec3(0.0)); // FUR_MARCH_PIXEL_LIGHT
    vec3 uvw = vec3(0.0);
    // Outer to inner is front to back: the shells are nested.
    for (int i = shells - 1; i >= 0; --i) {
        float h = float(i + 1) / count; // shell_height()
        float t;
        vec3 n, b, p;
        if (!shell_point(o, d, h, t, p, n)) break; // the ray passes outside: it misses those inside too
        if (t > scene) break;                   // hidden, and so is every shell further in
#ifndef FUR_MARCH_PIXEL_TREMBLE
        tremble = tremble_at(n);
#endif
        shell_root(p, h, tremble, n, b);
        vec2 duv_x, duv_y;
#ifdef FUR_MARCH_SCREEN_LOD
        uvw = hair_coordinate(n);
        hair_screen_derivatives(uvw, n, duv_x, duv_y);
#else
        float r = u_core + u_depth * h;
        uvw = hair_coordinate(n, footprint(d, d_x, n, t, r), footprint(d, d_y, n, t, r), duv_x, duv_y);
#endif
        vec4 hair = textureGrad(u_hair, uvw, duv_x * lod_scale, duv_y * lod_scale);
        float fade = i == shells - 1 ? clamp(count - float(shells - 1), 0.0, 1.0) : 1.0; // shell_fade()
        float a = hair_alpha(hair, h, v_exponent, fade);
#ifdef FUR_MARCH_PIXEL_LIGHT
        float w = (a < 1.0 / 255.0 ? 0.0 : a) * (1.0 - sum.a); // as the shells discard
        sum.a += w;
        mean = MeanSample(mean.h + w * h, mean.t + w * t, mean.hair + w * hair, mean.n + w * n, mean.b + w * b);
#else
        if (a < 1.0 / 255.0) continue; // as the shells discard
        vec3 color = shade_sample(hair, uvw, h, o + t * d, n, b);
        sum += vec4(color, 1.0) * (a * (1.0 - sum.a));
#endif
        if (sum.a > kOpaque) break;
    }
    if (sum.a < 1.0 / 255.0) discard;
#ifdef FUR_MARCH_PIXEL_LIGHT
    float w = 1.0 / sum.a; // the samples' weights are their shares of the composite
    sum.rgb = sum.a * shade_sample(mean.hair * w, uvw, mean.h * w, o + (mean.t * w) * d, normalize(mean.n), mean.b * w);
#endif
    o_color = vec4(sum.rgb / sum.a, sum.a);
}
