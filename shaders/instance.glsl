// Per-instance placement shared by bodies and fur shells (render/instance_records.h):
// position + radius, orientation quaternion, and the rotation by it.
layout(location = 4) in vec4 i_position_radius;
layout(location = 5) in vec4 i_orientation; // xyzw quaternion, model to world

vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
