// The fur's light that is smooth across a shell: what depends on the surface
// normal n, the strand t, the eye and the light, not on the hair texel
// (Kajiya-Kay, the ball's own shade, sky and floor light, light through the
// tips). fur_shade() (fur_shading.glsl) evaluates it per fragment; with
// FUR_VERTEX_LIGHT (fur.vertex_light) fur.vert evaluates it per shell vertex
// and the fragment only multiplies in the hair's colour and its self-shadow.
// Needs frame.glsl and lighting.glsl (sky_light).
#ifndef FUR_LIGHT_GLSL
#define FUR_LIGHT_GLSL

uniform float u_rim; // strength of the light through the tips

const float kRootShade = 0.12; // light reaching the roots, relative to the tips

// The light on a shell point, each term to be multiplied by the hair's
// albedo a, the coat's self-shadow s and the light colour L as
//   a * sky + (a * diffuse + specular * kk_specular(sine2)) * L * s + a * a * rim * L.
// The specular lobe itself is left to the fragment: its argument varies
// slowly across a shell, the narrow lobe does not.
struct FurLight {
    vec3 sky;       // sky and floor light (already shell-occluded)
    float diffuse;  // Kajiya-Kay diffuse, times the ball's shade and the casters' shadow
    float specular; // the specular's strength, times the same
    float sine2;    // sin^2 of the strand's angle to the half vector: the lobe's argument
    float rim;      // light through the tips, times the casters' shadow
};

// Kajiya-Kay's specular lobe sin(t, hv)^60 from sin^2: (sin^2)^30 by squaring.
float kk_specular(float sine2) {
    float x2 = sine2 * sine2, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
    return x16 * x8 * x4 * x2;
}

// Shell occlusion: roots darker than tips.
float fur_occlusion(float h) { return mix(kRootShade, 1.0, h); }

// Sky and floor light on the hair by its direction (between the strand and
// the surface normal), dimmed by the fur above it: the shell occlusion, once
// more for the sky, whose light crosses the coat at every slant, than for
// light from straight above.
vec3 fur_sky(vec3 n, vec3 t, float occlusion) {
#ifdef FUR_SKY
    return sky_light(normalize(n + t)) * (occlusion * occlusion);
#else
    return u_ambient.rgb * occlusion;
#endif
}

// Light through the tips: with the sun behind a tribble, thin hair at its
// rim scatters light forward to the eye (Marschner's TT lobe, cheaply),
// tinted by the hair twice over (the caller multiplies by albedo squared).
float fur_rim(vec3 n, vec3 v, vec3 l, float h) {
#ifdef FUR_RIM
    float behind = max(-dot(v, l), 0.0);
    behind *= behind * behind;
    float edge = 1.0 - abs(dot(n, v));
    return u_rim * behind * behind * edge * edge * h * h;
#else
    return 0.0;
#endif
}

// Unit normal n and strand t at world point `world`, height h, with
// `shadow` of the light reaching it past other casters.
FurLight fur_light(vec3 n, vec3 t, vec3 world, float h, float shadow) {
    vec3 l = u_light_direction.xyz;
    vec3 v = normalize(u_eye.xyz - world);
    vec3 hv = normalize(l + v);
    // Kajiya-Kay: light scattered by a cylinder depends on the strand's angle
    // to the light, not on a surface normal.
    float tl = dot(t, l), th = dot(t, hv);
    // Pure Kajiya-Kay darkens hair pointing straight at the light (the top of a
    // ball under a high sun); real fur scatters some light there anyway.
    float diffuse = mix(sqrt(max(1.0 - tl * tl, 0.0)), 1.0, 0.4);
    // Hair on the side of the ball away from the light is in the ball's shade.
    float lit = shadow * clamp(dot(n, l) * 0.7 + 0.3, 0.0, 1.0);
    return FurLight(fur_sky(n, t, fur_occlusion(h)), diffuse * 0.75 * lit, 0.12 * lit, max(1.0 - th * th, 0.0),
                    fur_rim(n, v, l, h) * shadow);
}

#endif
