// The light reaching a point of the coat past other casters (shadow.glsl),
// for the shells (fur.vert, per vertex) and the march (fur_march.frag).
// Fur does not shadow itself through the map: a shell's own hairs above it
// would, and how densely depends on how many shells the shadow pass drew
// (fur.shadow_shells), so 3 shells would darken the whole coat and 128
// hardly at all. The lookup is lifted toward the light past the fur above
// height h; self-shadowing is the analytic root occlusion (fur_shading.glsl),
// and the core and other tribbles still shadow it. Needs u_depth.
float fur_light_visibility(vec3 world, vec3 normal, float h, float radius) {
    float above = radius * u_depth * (1.25 - h);
    vec3 lifted = world + u_light_direction.xyz * (above / max(dot(normal, u_light_direction.xyz), 0.3));
    return light_visibility(lifted, normal);
}
