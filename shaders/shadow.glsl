// Shadow lookup used by every lit shader: 1 where the light reaches
// world_position, 0 in full shadow. Until the shadow-map pass lands the light
// reaches everything.
float light_visibility(vec3 world_position, vec3 world_normal) { return 1.0; }
