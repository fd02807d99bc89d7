#include "light/shadow_frustum.h"

#include "core/finite.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/frustum.h"

namespace tribbles {
namespace {

constexpr int kSizeStepsPerOctave = 8;
constexpr float kMinExtent = 0.25f;   // metres: never zoom the map in further
constexpr float kDepthMargin = 0.05f; // metres beyond the nearest caster and farthest receiver
constexpr int kMaxPolygon = 16;       // a quad clipped by six planes has at most 10 corners

struct Polygon {
    std::array<glm::vec3, kMaxPolygon> v;
    int n = 0;
};

// Sutherland-Hodgman: keeps the part of `p` where dot(plane.xyz, x) + plane.w >= 0.
void clip(const Polygon& in, const glm::vec4& plane, Polygon* out) {
    out->n = 0;
    for (int i = 0; i < in.n; ++i) {
        const glm::vec3& a = in.v[i];
        const glm::vec3& b = in.v[(i + 1) % in.n];
        const float da = glm::dot(glm::vec3(plane), a) + plane.w, db = glm::dot(glm::vec3(plane), b) + plane.w;
        if (da >= 0 && out->n < kMaxPolygon) out->v[out->n++] = a;
        if ((da >= 0) != (db >= 0) && out->n < kMaxPolygon) out->v[out->n++] = a + (b - a) * (da / (da - db));
    }
}

Polygon clip_all(Polygon p, const glm::vec4* planes, int count) {
    Polygon tmp;
    for (int i = 0; i < count && p.n > 0; ++i) {
        clip(p, planes[i], &tmp);
        p = tmp;
    }
    return p;
}

// Light-space bounds of what is accumulated.
struct Bounds {
    glm::vec2 lo{INFINITY}, hi{-INFINITY};
    float z_min = INFINITY; // farthest from the light
    bool any() const { return lo.x <= hi.x; }
    void add(const glm::vec3& p, float r) {
        lo = glm::min(lo, glm::vec2(p) - r);
        hi = glm::max(hi, glm::vec2(p) + r);
        z_min = std::min(z_min, p.z - r);
    }
};

// Adds the corners of room-box intersect camera-frustum: the box's faces clipped by
// the frustum and the frustum's faces clipped by the box are together the
// intersection's boundary, so their corners are its vertices.
void add_visible_room(const Aabb& box, const glm::mat4& view_projection, const glm::mat3& to_light, Bounds* b) {
    const glm::mat4 inverse = glm::inverse(view_projection);
    if (!finite(inverse)) { // no usable camera: treat the whole room as seen
        for (int i = 0; i < 8; ++i)
            b->add(to_light * glm::vec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                        i & 4 ? box.max.z : box.min.z), 0);
        return;
    }
    const Frustum frustum = Frustum::from_matrix(view_projection);
    std::array<glm::vec3, 8> corners; // NDC cube corners, bit 0: x, bit 1: y, bit 2: z
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 p = inverse * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1);
        corners[i] = glm::vec3(p) / p.w;
    }
    const glm::vec4 box_planes[6] = {{1, 0, 0, -box.min.x}, {-1, 0, 0, box.max.x}, {0, 1, 0, -box.min.y},
                                     {0, -1, 0, box.max.y}, {0, 0, 1, -box.min.z}, {0, 0, -1, box.max.z}};
    // Each cube face as four corner indices around it (orientation does not matter to clipping).
    static const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    const auto add_polygon = [&](const Polygon& p) {
        for (int i = 0; i < p.n; ++i) b->add(to_light * p.v[i], 0);
    };
    for (const auto& f : faces) {
        Polygon box_face, frustum_face;
        box_face.n = frustum_face.n = 4;
        for (int k = 0; k < 4; ++k) {
            const int i = f[k];
            box_face.v[k] = {i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                             i & 4 ? box.max.z : box.min.z};
            frustum_face.v[k] = corners[i];
        }
        add_polygon(clip_all(box_face, frustum.planes.data(), 6));
        add_polygon(clip_all(frustum_face, box_planes, 6));
    }
}

} // namespace

float quantize_extent(float extent) {
    const float e = std::max(extent, kMinExtent);
    return std::exp2(std::ceil(std::log2(e) * kSizeStepsPerOctave) / kSizeStepsPerOctave);
}

ShadowFrustum fit_shadow_frustum(const ShadowFitInput& in) {
    ShadowFrustum f;
    f.basis = light_basis(in.direction_to_light);
    const glm::mat3 to_light = glm::transpose(glm::mat3(f.basis.right, f.basis.up, f.basis.toward));

    Bounds receivers;
    add_visible_room(in.room, in.camera_view_projection, to_light, &receivers);
    const Frustum camera = Frustum::from_matrix(in.camera_view_projection);
    float caster_z_max = -INFINITY;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner(i & 1 ? in.room.max.x : in.room.min.x, i & 2 ? in.room.max.y : in.room.min.y,
                               i & 4 ? in.room.max.z : in.room.min.z);
        caster_z_max = std::max(caster_z_max, glm::dot(f.basis.toward, corner));
    }
    for (std::size_t i = 0; i < in.sphere_count; ++i) {
        const glm::vec3 c(in.spheres[i]);
        const float r = in.spheres[i].w + in.sphere_margin;
        if (!std::isfinite(c.x + c.y + c.z + r)) continue;
        const glm::vec3 l = to_light * c;
        caster_z_max = std::max(caster_z_max, l.z + r);
        if (camera.intersects_sphere(c, r)) receivers.add(l, r);
    }
    if (!receivers.any()) return f;

    // Window: size quantised, corner snapped to the texel grid that size
    // implies. One texel of slack on each side keeps the receivers inside
    // after the corner moves down to the grid.
    const float size = float(std::max(in.map_size, 16));
    const glm::vec2 extent = (receivers.hi - receivers.lo) * (1.0f + 2.0f / size);
    f.window_size = {quantize_extent(extent.x), quantize_extent(extent.y)};
    f.texel_size = f.window_size / size;
    f.window_min = glm::floor(receivers.lo / f.texel_size) * f.texel_size;

    f.near_z = caster_z_max + kDepthMargin;
    f.far_z = receivers.z_min - kDepthMargin;
    f.view = light_view_matrix(f.basis);
    // Light-space z grows toward the light; eye-space depth is -z.
    f.projection = glm::ortho(f.window_min.x, f.window_min.x + f.window_size.x, f.window_min.y,
                              f.window_min.y + f.window_size.y, -f.near_z, -f.far_z);
    f.view_projection = f.projection * f.view;
    f.empty = false;
    return f;
}

} // namespace tribbles
