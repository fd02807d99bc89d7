// FUR_MARCH_HEAD_ON_SHELLS (fur.march_head_on_shells, render/fur_march.h):
// fewer shells where the ray runs along the hair. There every crossing sits
// over nearly the same root, so fewer samples of it at the count-matched
// opacity change little; across the hair (near the silhouette) each crossing
// meets another hair and the coat keeps its count. The share kept is
// mix(FUR_MARCH_HEAD_ON_SHELLS, 1, sin^2) of the ray's angle to the strand
// at mid height over the unbent outer sphere's crossing, never under
// FUR_MARCH_HEAD_ON_MIN shells (nor over the tribble's count). The ray is
// the 2x2 quad's centre ray, so a quad's lanes walk the same heights and its
// screen derivatives stay on one shell (a count per lane: shell steps
// between lanes show as specks).
float head_on_count(vec3 o, vec3 d, vec3 d_x, vec3 d_y, vec3 bend, float count) {
    vec2 to_centre = 1.0 - 2.0 * fract(gl_FragCoord.xy * 0.5);
    vec3 dq = normalize(d + d_x * to_centre.x + d_y * to_centre.y);
    float r = u_core + u_depth, od = dot(o, dq);
    float miss = dot(o, o) - od * od - r * r; // >= 0: the ray passes outside the outer sphere
    vec3 n = (o - (od + sqrt(max(-miss, 0.0))) * dq) / r;
    float along = dot(dq, normalize(n + bend)); // strand n + 2 h bend at h = 1/2
    float across = miss >= 0.0 ? 1.0 : clamp(1.0 - along * along, 0.0, 1.0);
    float pixel = count * mix(FUR_MARCH_HEAD_ON_SHELLS, 1.0, across);
    return max(pixel, min(count, FUR_MARCH_HEAD_ON_MIN));
}
