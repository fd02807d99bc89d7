// Per-instance placement of a body: position + radius, orientation quaternion.
layout(location = 4) in vec4 i_position_radius;
layout(location = 5) in vec4 i_orientation; // xyzw quaternion, model to world

vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
