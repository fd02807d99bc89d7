// The march's lighting per pixel (shaders/fur_march.frag without
// FUR_MARCH_EXACT): one shadow lookup where the view ray crosses the middle
// height, and the smooth terms of fur_light() (sky and rim light) where it
// crosses the heights 0, top/2 and top (top: the outermost shell's; where
// the ray passes outside one or the scene hides it, at the next one out),
// with the quadratic through the three in h between them. A sample pays for
// its hair's colour, its strand's Kajiya-Kay lobes, its facing and the coat's
// shadow over it (fur_shade_lit, fur_self_shadow_at: in model space, the
// light and half vectors turned once per pixel). Approximated: the sky and
// rim light (interpolated), the shadow (one lookup for the pixel), the half
// vector (the outermost crossing's). Needs shell_crossing() and the frag's
// inputs.

FurLight g_light[3]; // at heights 0, top / 2, top (their sky and rim used)
float g_top, g_shadow;
vec3 g_light_direction, g_half; // model space

// The crossing of height h, or (unchanged) the one outside it where the ray
// passes outside h's or the scene (at `scene` along the ray) hides it.
void cross_or_keep(vec3 o, vec3 d, float h, float scene, inout vec3 p, inout vec3 n, inout vec3 b) {
    float t;
    vec3 n2, b2;
    if (!shell_crossing(o, d, h, t, n2, b2) || t > scene) return;
    p = o + t * d;
    n = n2;
    b = b2;
}

vec3 world_point(vec3 p) { return v_position_radius.xyz + rotate(v_orientation, p * v_position_radius.w); }

// fur_light() there (its strand lobes and facing go unused: per sample).
FurLight light_at(float h, float shadow, vec3 p, vec3 n, vec3 b) {
    vec4 q = v_orientation;
    return fur_light(rotate(q, n), rotate(q, normalize(n + 2.0 * h * b)), world_point(p), h, shadow);
}

// The three lights for a ray whose crossing with the outermost shell (height
// `top`) is p, n, b.
void light_coat(vec3 o, vec3 d, float scene, float top, vec3 p, vec3 n, vec3 b) {
    vec4 q = v_orientation;
    g_top = top;
    g_light_direction = rotate_inverse(q, u_light_direction.xyz);
    g_half = normalize(g_light_direction - d);
    vec3 p1 = p, n1 = n, b1 = b;
    cross_or_keep(o, d, 0.5 * top, scene, p1, n1, b1);
    float shadow = fur_light_visibility(world_point(p1), rotate(q, n1), 0.5 * top, v_position_radius.w);
    g_shadow = shadow;
    g_light[2] = light_at(top, shadow, p, n, b);
    g_light[1] = light_at(0.5 * top, shadow, p1, n1, b1);
    cross_or_keep(o, d, 0.0, scene, p1, n1, b1);
    g_light[0] = light_at(0.0, shadow, p1, n1, b1);
}

// A sample lit from the three lights: the quadratic through them at h.
// The weights of the quadratic through x = 0, 1/2, 1.
vec3 quadratic_weights(float x) { return vec3(2.0 * (x - 0.5) * (x - 1.0), -4.0 * x * (x - 1.0), 2.0 * x * (x - 0.5)); }

vec3 shade_sample(vec4 hair, vec3 uvw, float h, vec3 p, vec3 n, vec3 b) {
    vec3 w = quadratic_weights(h / g_top);
    vec3 strand = normalize(n + 2.0 * h * b);
    float cosine = dot(n, g_light_direction);
    FurLight f = FurLight(g_light[0].sky * w.x + g_light[1].sky * w.y + g_light[2].sky * w.z, g_shadow, cosine,
                          dot(strand, g_light_direction), dot(strand, g_half),
                          dot(vec3(g_light[0].rim, g_light[1].rim, g_light[2].rim), w));
#ifdef OUTPUT_SHADOW_TERM // the benchmark's shadow region (render/renderer.h)
    return vec3(g_shadow);
#endif
    return encode_display(fur_shade_lit(f, v_color, hair, h, fur_self_shadow_at(uvw, hair, h, cosine)));
}
