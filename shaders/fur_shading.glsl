// Fur shading beyond Kajiya-Kay (docs/fur.md): a colour per hair, sky light
// by strand direction, the coat shadowing itself along the light, and light
// through the tips. Each term is compiled in by a define (render/fur_pass.cpp)
// and the fur shades as before without it; fur_shade() at the end puts them
// together with Kajiya-Kay. Needs fur_hair.glsl (the marched self-shadow
// samples the coverage) and lighting.glsl.

uniform float u_hair_hue;        // largest hue turn of one hair, radians
uniform float u_hair_saturation; // largest saturation change of one hair
uniform float u_rim;             // strength of the light through the tips
uniform float u_core;            // core radius / radius (also fur.vert's)
uniform float u_depth;           // fur depth / radius (also fur.vert's)
uniform float u_optical_depth[9]; // the coat's optical depth above heights 0, 1/8 .. 1 (fur/fur_self_shadow.h)
uniform float u_extinction;      // optical depth per unit of height and of -ln(1 - coverage) (the same medium)

const float kLowestCosine = 0.35; // light slanting further runs through no more fur than this
const float kRootShade = 0.12;    // light reaching the roots, relative to the tips

// A hair's colour from its coat colour: its seeded shade (hair.b, which
// also sets how pale it is) and its seeded hue turn (hair.a, the tremble
// phase's second use), brighter toward the tip. Only the texel decides, so
// the same hair keeps one colour on every shell; a far, filtered texel
// averages toward the coat's colour. fur/coat_color.cpp is its reference.
vec3 hair_albedo(vec3 coat, vec4 hair, float h) {
    float variation = (hair.b - 0.5) * 0.6;
    vec3 c = coat;
#ifdef FUR_HAIR_HUE
    // Turn the colour about the grey axis and scale its distance from it.
    vec3 grey = vec3((c.r + c.g + c.b) / 3.0);
    vec3 chroma = c - grey;
    float angle = (hair.a - 0.5) * 2.0 * u_hair_hue;
    vec3 turned = chroma * cos(angle) + 0.57735 * vec3(chroma.b - chroma.g, chroma.r - chroma.b, chroma.g - chroma.r) * sin(angle);
    c = max(grey + turned * (1.0 - (hair.b - 0.5) * 2.0 * u_hair_saturation), 0.0);
#endif
    return c * (1.0 + variation) * mix(1.0, 1.25, h);
}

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

#ifdef FUR_SELF_SHADOW
// Light reaching height h through the coat above it, with hair coverage c
// standing for an opacity of c per 1/32 of the depth crossed straight, a
// tenth of which leaves the beam (fur/fur_self_shadow.h: the medium).
float fur_transmittance(float optical_depth, float cosine) {
    return exp(-optical_depth / max(cosine, kLowestCosine));
}

#if FUR_SELF_SHADOW > 1
// Reference: walk FUR_SELF_SHADOW steps toward the light through the hair
// layout itself, so hairs shadow their neighbours (a hair's own texels,
// known by its seeded phase, do not: the shell is its lit surface). Offsets
// on the sphere turn into layout coordinates through the screen
// derivatives of both.
float fur_self_shadow_marched(vec3 uvw, float h, vec3 n, vec3 l, float own_phase) {
    vec3 p = normalize(v_normal);
    vec3 dp1 = dFdx(v_normal), dp2 = dFdy(v_normal);
    vec2 duv1 = dFdx(uvw.xy), duv2 = dFdy(uvw.xy);
    vec3 perp2 = cross(dp2, p), perp1 = cross(p, dp1);
    float det = dot(dp1, perp2);
    float inv = abs(det) > 1e-12 ? 1.0 / det : 0.0;
    vec3 grad_u = (perp2 * duv1.x + perp1 * duv2.x) * inv;
    vec3 grad_v = (perp2 * duv1.y + perp1 * duv2.y) * inv;
    float cosine = max(dot(n, l), kLowestCosine);
    // Tangential travel per unit of height climbed, on the unit sphere.
    vec3 slide = (l - n * dot(n, l)) / cosine * (u_depth / (u_core + u_depth * h));
    float dh = (1.0 - h) / float(FUR_SELF_SHADOW);
    float log_t = 0.0;
    for (int k = 1; k <= FUR_SELF_SHADOW; ++k) {
        float rise = (float(k) - 0.5) * dh;
        vec3 offset = slide * rise;
        vec2 uv = uvw.xy + vec2(dot(grad_u, offset), dot(grad_v, offset));
        vec4 hair = textureGrad(u_hair, vec3(uv, uvw.z), duv1, duv2);
        if (abs(hair.a - own_phase) < 1e-4) continue;
        log_t += log(1.0 - min(hair_coverage(hair, h + rise), 0.999));
    }
    return exp(log_t * u_extinction * dh / cosine);
}
#endif
#endif

// How much of the light reaching this shell gets down to its hair: without
// self-shadowing the old fixed root occlusion, with it the coat above along
// the light, from its mean density or (reference) marched through its hairs.
float fur_self_shadow(vec3 uvw, vec4 hair, float h, vec3 n, vec3 l, float occlusion) {
#ifndef FUR_SELF_SHADOW
    return occlusion;
#elif FUR_SELF_SHADOW > 1
    return fur_self_shadow_marched(uvw, h, n, l, hair.a);
#else
    // The coat stretched by s (a beat) holds at h what it held at h / s,
    // over s times the height: the march sees its hairs stretch too.
    float s = hair_stretch(hair);
    float x = clamp(h / s, 0.0, 1.0) * 8.0;
    int i = min(int(x), 7);
    return fur_transmittance(s * mix(u_optical_depth[i], u_optical_depth[i + 1], x - float(i)), dot(n, l));
#endif
}

// Light through the tips: with the sun behind a tribble, thin hair at its
// rim scatters light forward to the eye (Marschner's TT lobe, cheaply),
// tinted by the hair twice over (fur_shade multiplies by albedo^2).
float fur_rim(vec3 n, vec3 v, vec3 l, float h) {
#ifdef FUR_RIM
    float behind = pow(max(-dot(v, l), 0.0), 6.0);
    float edge = 1.0 - abs(dot(n, v));
    return u_rim * behind * edge * edge * h * h;
#else
    return 0.0;
#endif
}

// The light on the hair at height h apart from the strand's own lobes (those
// are fur_strand_light's): `hair` is its texel at layout coordinate `uvw`
// (for the self-shadow), n the world surface normal and t the strand
// direction (unit), at world point `world`, with `shadow` of the light
// reaching it past other casters.
struct FurLight {
    vec3 sky;     // sky and floor light on it (times the albedo)
    float lit;    // share of the sun's light reaching it
    vec3 through; // light through the tips (times the albedo squared)
};
FurLight fur_light(vec4 hair, vec3 uvw, float h, vec3 n, vec3 t, vec3 world, float shadow) {
    vec3 l = u_light_direction.xyz;
    vec3 v = normalize(u_eye.xyz - world);
    // Darker at the root, a little brighter toward the tip where more light gets in.
    float occlusion = mix(kRootShade, 1.0, h);
    // Hair on the side of the ball away from the light is in the ball's shade.
    float facing = clamp(dot(n, l) * 0.7 + 0.3, 0.0, 1.0);
    FurLight f;
    f.sky = fur_sky(n, t, occlusion);
    f.lit = shadow * facing * fur_self_shadow(uvw, hair, h, n, l, occlusion);
    f.through = fur_rim(n, v, l, h) * u_light_color.rgb * shadow;
    return f;
}

// The light leaving hair of colour `albedo` along strand t (unit) lit by f,
// with l toward the light and hv halfway between it and the eye. Kajiya-Kay:
// light scattered by a cylinder depends on the strand's angle to the light,
// not on a surface normal.
vec3 fur_strand_light(vec3 albedo, vec3 t, vec3 l, vec3 hv, FurLight f) {
    float tl = dot(t, l), th = dot(t, hv);
    // Pure Kajiya-Kay darkens hair pointing straight at the light (the top of a
    // ball under a high sun); real fur scatters some light there anyway.
    float diffuse = mix(sqrt(max(1.0 - tl * tl, 0.0)), 1.0, 0.4);
    float specular = pow(sqrt(max(1.0 - th * th, 0.0)), 60.0) * 0.12;
    return albedo * f.sky + (albedo * diffuse * 0.75 + vec3(specular)) * u_light_color.rgb * f.lit
           + albedo * albedo * f.through;
}

// The light leaving the hair at height h (linear colour): coat colour `coat`,
// the rest as fur_light(). Each hair its own colour (seeded).
vec3 fur_shade(vec3 coat, vec4 hair, vec3 uvw, float h, vec3 n, vec3 t, vec3 world, float shadow) {
    vec3 hv = normalize(u_light_direction.xyz + normalize(u_eye.xyz - world));
    return fur_strand_light(hair_albedo(coat, hair, h), t, u_light_direction.xyz, hv,
                            fur_light(hair, uvw, h, n, t, world, shadow));
}
