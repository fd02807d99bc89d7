// Sky and bounce light, one term shared by the room, the cores and the fur
// (docs/light.md): the light arriving around direction d from the sky above
// (u_ambient, brighter toward the sun, as the sky pass draws it), from the
// floor below, which bounces the sky and, where the sun reaches it, the sun,
// and from the walls the sun shines on, which stand on the side away from
// it and bounce most when it is low. Faces turned up get the sky, faces
// turned down the floor's bounce, darker when the walls shade most of it.

const vec3 kFloorAlbedo = vec3(0.50, 0.44, 0.37); // tiles and grout on average (room.frag)
const vec3 kWallAlbedo = vec3(0.70, 0.64, 0.60);  // bricks on average (room.frag)
const float kFloorSunlit = 0.5;                    // share of the floor the sun reaches when high
const float kWallBounce = 0.05;                    // sunlit walls' share of the view from the room's middle
const float kSkyGlow = 0.08;                       // the sky around the sun, relative to the sun

vec3 sky_light(vec3 d) {
    vec3 l = u_light_direction.xyz;
    float sun_up = max(l.y, 0.0), sun_across = sqrt(max(1.0 - sun_up * sun_up, 0.0));
    vec3 bounce = kFloorAlbedo * (u_ambient.rgb + u_light_color.rgb * (sun_up * kFloorSunlit * smoothstep(0.1, 0.7, sun_up)));
    float up = 0.5 + 0.5 * d.y;
    vec3 toward_sun = vec3(l.x, 0.0, l.z) / max(sun_across, 1e-4);
    float glow = kSkyGlow * up * (0.5 + 0.5 * dot(d, l));
    float walls = kWallBounce * sun_across * max(-dot(d, toward_sun), 0.0);
    return mix(bounce, u_ambient.rgb, up) + u_light_color.rgb * (glow + walls * kWallAlbedo);
}
