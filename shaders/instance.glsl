// Per-instance placement shared by bodies and fur shells (render/instance_records.h):
// position + radius, orientation quaternion, and the rotation by it.
#include "quaternion.glsl"
layout(location = 4) in vec4 i_position_radius;
layout(location = 5) in vec4 i_orientation; // xyzw quaternion, model to world

