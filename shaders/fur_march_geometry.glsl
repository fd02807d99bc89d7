// Geometry of the ray-marched coat (shaders/fur_march.frag): where a view ray
// meets a shell, and which hair-layout texel lies under a point of the unit
// sphere. The layout is per cube face (scene/mesh_data.h make_cube_sphere):
// a face's uv is the cube point that cube_sphere_point() warps onto the
// sphere, so the coordinate under a sphere point is that warp undone.

// Near crossing of the ray o + t d (d unit) with the sphere of radius r about
// the origin: false where it misses.
bool sphere_near_hit(vec3 o, vec3 d, float r, out float t) {
    float b = dot(o, d);
    float disc = b * b - (dot(o, o) - r * r);
    t = -b - sqrt(max(disc, 0.0));
    return disc >= 0.0 && t > 0.0;
}

// The cube face of unit direction n: its layer (make_cube_sphere's face
// order +x, -x, +y, -y, +z, -z) and its axes u, v, each as the mesh's.
float cube_face(vec3 n, out vec3 u, out vec3 v, out vec3 normal) {
    vec3 a = abs(n);
    if (a.x >= a.y && a.x >= a.z) {
        float s = n.x >= 0.0 ? 1.0 : -1.0;
        normal = vec3(s, 0.0, 0.0); u = vec3(0.0, 0.0, -s); v = vec3(0.0, 1.0, 0.0);
        return s > 0.0 ? 0.0 : 1.0;
    }
    if (a.y >= a.z) {
        float s = n.y >= 0.0 ? 1.0 : -1.0;
        normal = vec3(0.0, s, 0.0); u = vec3(s, 0.0, 0.0); v = vec3(0.0, 0.0, -1.0);
        return s > 0.0 ? 2.0 : 3.0;
    }
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    normal = vec3(0.0, 0.0, s); u = vec3(s, 0.0, 0.0); v = vec3(0.0, 1.0, 0.0);
    return s > 0.0 ? 4.0 : 5.0;
}

// The inverse of the spherified cube's warp (scene/mesh_data.cpp): the cube
// point (-1..1 on the face) under the sphere point whose coordinates along
// the face's axes are p.
vec2 unwarp_cube(vec2 p) {
    vec2 p2 = 2.0 * p * p;
    vec2 diff = vec2(p2.x - p2.y, p2.y - p2.x);
    float ii = (diff.y - 3.0) * (diff.y - 3.0);
    float s = 3.0 - sqrt(max(ii - 12.0 * p2.x, 0.0));
    return sign(p) * sqrt(max(diff + s, 0.0)) * 0.70710678;
}

// The layout coordinate (uv, layer) under unit direction n and its
// derivatives along the sphere offsets dn_x, dn_y (one pixel each), worked
// out by differencing the warp.
vec3 hair_coordinate(vec3 n, vec3 dn_x, vec3 dn_y, out vec2 duv_x, out vec2 duv_y) {
    vec3 u, v, f;
    float layer = cube_face(n, u, v, f);
    vec2 uv = unwarp_cube(vec2(dot(n, u), dot(n, v)));
    vec3 nx = normalize(n + dn_x), ny = normalize(n + dn_y);
    duv_x = 0.5 * (unwarp_cube(vec2(dot(nx, u), dot(nx, v))) - uv);
    duv_y = 0.5 * (unwarp_cube(vec2(dot(ny, u), dot(ny, v))) - uv);
    return vec3(uv * 0.5 + 0.5, layer);
}

// The layout coordinate (uv, layer) under unit direction n: cube_face's
// choice and axes as selects rather than branches (llvmpipe runs every
// branch of an `if`).
vec3 hair_coordinate(vec3 n) {
    vec3 a = abs(n);
    vec3 s = vec3(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0, n.z >= 0.0 ? 1.0 : -1.0);
    bool x = a.x >= a.y && a.x >= a.z, y = a.y >= a.z;
    vec2 p = x ? vec2(-s.x * n.z, n.y) : y ? vec2(s.y * n.x, -n.z) : vec2(s.z * n.x, n.y);
    float layer = x ? 0.5 - 0.5 * s.x : y ? 2.5 - 0.5 * s.y : 4.5 - 0.5 * s.z;
    return vec3(unwarp_cube(p) * 0.5 + 0.5, layer);
}

// The layout coordinate's derivatives across this pixel's quad (one pixel
// each): the quad's lanes compute their crossings of the same shell, so
// these are the shell's own, as a shell fragment's texture() takes them
// (llvmpipe runs lanes that left the loop too, on their last crossing; a
// GPU leaves them undefined: fur.march_screen_lod=0 there). Where the quad
// straddles a face seam the uv jump is no derivative: there, the root's
// turn times 0.75, the layout's scale at a face edge (0.505 along the edge
// to 0.862 across it, texture units per radian; the larger side errs
// towards blur).
void hair_screen_derivatives(vec3 uvw, vec3 n, out vec2 duv_x, out vec2 duv_y) {
    const float kEdgeScale = 0.75;
    duv_x = dFdx(uvw.xy);
    duv_y = dFdy(uvw.xy);
    if (dFdx(uvw.z) != 0.0) duv_x = vec2(kEdgeScale * length(dFdx(n)), 0.0);
    if (dFdy(uvw.z) != 0.0) duv_y = vec2(kEdgeScale * length(dFdy(n)), 0.0);
}

// A pixel's footprint on a sphere of radius r at the hit o + t d with unit
// normal n: the ray offsets t * dd (one pixel) slid along the ray onto the
// tangent plane, as a flat shell triangle there sees them, over r (a turn of
// the direction). Grazing rays are clamped: a triangle never gets flatter.
vec3 footprint(vec3 d, vec3 dd, vec3 n, float t, float r) {
    float cosine = dot(d, n);
    cosine = cosine < 0.0 ? min(cosine, -0.05) : max(cosine, 0.05);
    return (dd - d * (dot(dd, n) / cosine)) * (t / r);
}
