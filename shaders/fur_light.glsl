// The fur's light that is smooth across a shell: what depends on the surface
// normal n, the strand t, the eye and the light, not on the hair texel
// (Kajiya-Kay, the ball's own shade, sky and floor light, light through the
// tips). fur_shade() (fur_shading.glsl) evaluates it per fragment; with
// FUR_VERTEX_LIGHT (fur.vertex_light) fur.vert evaluates it per shell vertex,
// and the fragment finishes it (fur_direct) and multiplies in the hair's
// colour and its self-shadow.
// Needs frame.glsl and lighting.glsl (sky_light).
#ifndef FUR_LIGHT_GLSL
#define FUR_LIGHT_GLSL

uniform float u_rim; // strength of the light through the tips

const float kRootShade = 0.12; // light reaching the roots, relative to the tips

// The light on a shell point: the dot products and terms that vary slowly
// across a shell. What bends sharply in them (the specular lobe, the square
// roots and clamps) is left to fur_direct(), per fragment: interpolated,
// the lobe would lose its peak between vertices 9 degrees apart.
struct FurLight {
    vec3 sky;     // sky and floor light (already shell-occluded)
    float shadow; // light reaching the point past other casters
    float cosine; // of the light to the surface normal
    float tl, th; // cosines of the strand to the light and to the half vector
    float rim;    // light through the tips, times the casters' shadow
};

// Kajiya-Kay's specular lobe sin(t, hv)^60 from its cosine: (1 - th^2)^30 by squaring.
float kk_specular(float th) {
    float x = max(1.0 - th * th, 0.0);
    float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
    return x16 * x8 * x4 * x2;
}

// The direct light's diffuse (x) and specular (y) strengths, to be
// multiplied by the coat's self-shadow and the light colour.
vec2 fur_direct(FurLight light) {
    // Pure Kajiya-Kay darkens hair pointing straight at the light (the top of a
    // ball under a high sun); real fur scatters some light there anyway.
    float diffuse = mix(sqrt(max(1.0 - light.tl * light.tl, 0.0)), 1.0, 0.4);
    // Hair on the side of the ball away from the light is in the ball's shade.
    float lit = light.shadow * clamp(light.cosine * 0.7 + 0.3, 0.0, 1.0);
    return vec2(diffuse * 0.75, kk_specular(light.th) * 0.12) * lit;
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
    // Kajiya-Kay: light scattered by a cylinder depends on the strand's angle
    // to the light, not on a surface normal.
    return FurLight(fur_sky(n, t, fur_occlusion(h)), shadow, dot(n, l), dot(t, l), dot(t, normalize(l + v)),
                    fur_rim(n, v, l, h) * shadow);
}

#endif
