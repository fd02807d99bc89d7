// Sky and bounce light, one term shared by the room, the cores and the fur
// (docs/light.md): the light arriving around direction d from the sky above
// (u_ambient, brighter toward the sun, as the sky pass draws it) and from
// the floor below, which bounces the sky and, where the sun reaches it, the
// sun. Faces turned up get the sky, faces turned down the floor's bounce,
// darker when the sun is low and the walls shade most of the floor.

const vec3 kFloorAlbedo = vec3(0.50, 0.44, 0.37); // tiles and grout on average (room.frag)
const float kFloorSunlit = 0.5;                    // share of the floor the sun reaches when high
const float kSkyGlow = 0.04;                       // the sky around the sun, relative to the sun

vec3 sky_light(vec3 d) {
    float sun_up = max(u_light_direction.y, 0.0);
    float sunlit = kFloorSunlit * smoothstep(0.1, 0.7, sun_up);
    vec3 bounce = kFloorAlbedo * (u_ambient.rgb + u_light_color.rgb * (sun_up * sunlit));
    float up = 0.5 + 0.5 * d.y;
    vec3 glow = u_light_color.rgb * (kSkyGlow * up * (0.5 + 0.5 * dot(d, u_light_direction.xyz)));
    return mix(bounce, u_ambient.rgb, up) + glow;
}
