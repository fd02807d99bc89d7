// The fur's bend (fur/fur_bend.cpp is the reference of this math): the
// tribble's bend vector (gravity + motion, in model space, in fur depths)
// plus the beat's tremble, never bending a shell inside out. Needs
// frame.glsl (u_time_beat).

// The same smooth field as tremble_direction() in fur/fur_bend.cpp.
vec3 tremble_direction(vec3 n, float time) {
    vec3 helper = abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t1 = normalize(cross(helper, n)), t2 = cross(n, t1);
    float phase = 6.2831853 * (n.x * 0.9 + n.y * 1.3 + n.z * 0.7);
    return t1 * sin(time * 23.0 + phase) + t2 * cos(time * 17.0 + phase * 1.3);
}

// The bend at unit-sphere point n; the tips move by it times the fur depth.
vec3 fur_bend(vec3 n, vec3 bend, float tremble, float max_inward) {
    bend += tremble_direction(n, u_time_beat.x) * (tremble * u_time_beat.y);
    float radial = dot(bend, n);
    if (radial < -max_inward) bend += n * (-max_inward - radial); // never inside out
    return bend;
}
