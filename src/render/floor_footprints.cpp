#include "render/floor_footprints.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {
namespace {

// A polygon in x, z with room for a caster's 8 points, their hull's 16
// slots of scratch and a point more from each of the 4 clips: footprints
// are made for every caster every frame, so they stay off the heap.
struct Polygon {
    std::array<glm::vec2, 24> points;
    std::size_t count = 0;
    std::size_t size() const { return count; }
    glm::vec2& operator[](std::size_t i) { return points[i]; }
    const glm::vec2& operator[](std::size_t i) const { return points[i]; }
    glm::vec2* begin() { return points.data(); }
    glm::vec2* end() { return points.data() + count; }
    const glm::vec2* begin() const { return points.data(); }
    const glm::vec2* end() const { return points.data() + count; }
    void push_back(const glm::vec2& p) { points[count++] = p; }
};

float cross(const glm::vec2& o, const glm::vec2& a, const glm::vec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Convex hull (Andrew's monotone chain), counter-clockwise in x, z.
Polygon convex_hull(Polygon p) {
    std::sort(p.begin(), p.end(),
              [](const glm::vec2& a, const glm::vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    Polygon h;
    h.count = 2 * p.size();
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); h[k++] = p[i++])
        while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0; h[k++] = p[i])
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h.count = k > 1 ? k - 1 : k;
    return h;
}

// Sutherland-Hodgman against one axis-aligned edge: keeps sign * (p[axis] - at) <= 0.
Polygon clip(const Polygon& in, int axis, float at, float sign) {
    Polygon out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const glm::vec2 &a = in[i], &b = in[(i + 1) % in.size()];
        const float da = sign * (a[axis] - at), db = sign * (b[axis] - at);
        if (da <= 0) out.push_back(a);
        if ((da < 0) != (db < 0) && da != db) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

void append_polygon(Polygon p, const FloorTop& floor, MeshData* out) {
    for (int axis = 0; axis < 2 && p.size() >= 3; ++axis) {
        p = clip(p, axis, floor.max[axis], 1.0f);
        if (p.size() >= 3) p = clip(p, axis, floor.min[axis], -1.0f);
    }
    if (p.size() < 3) return;
    const glm::vec3 n = floor.vertex.normal, t = glm::vec3(floor.vertex.tangent), b = glm::cross(n, t);
    const auto first = std::uint32_t(out->vertices.size());
    for (const glm::vec2& q : p) {
        Vertex v = floor.vertex;
        v.position = glm::vec3(q.x, floor.height, q.y);
        v.uv = glm::vec2(glm::dot(v.position, t), glm::dot(v.position, b)) * floor.uv_per_metre;
        out->vertices.push_back(v);
    }
    // Counter-clockwise in x, z is clockwise seen from above: fan the other way.
    for (std::uint32_t i = 1; i + 1 < p.size(); ++i)
        out->indices.insert(out->indices.end(), {first, first + i + 1, first + i});
}

} // namespace

void floor_footprints(const ShadowCasters& casters, const FloorTop& floor, MeshData* out) {
    out->vertices.clear();
    out->indices.clear();
    const glm::vec3 l = casters.light_direction;
    if (!(l.y > 1e-3f) || !std::isfinite(casters.reach)) return;
    // Along the light onto the floor's plane.
    const auto project = [&](const glm::vec3& p) {
        const glm::vec3 q = p - l * ((p.y - floor.height) / l.y);
        return glm::vec2(q.x, q.z);
    };
    const glm::vec2 across_light(l.x, l.z);
    const glm::vec2 h = glm::length(across_light) > 1e-6f ? glm::normalize(across_light) : glm::vec2(1, 0);
    const glm::vec2 k(-h.y, h.x);
    // A regular octagon around the unit circle, scaled to each ellipse.
    constexpr float kPi = 3.14159265f;
    const float grow = 1.0f / std::cos(kPi / 8.0f);
    for (const ShadowCasterSphere& s : casters.spheres) {
        const float r = s.radius + casters.reach;
        const glm::vec2 c = project(s.center);
        Polygon p;
        for (int i = 0; i < 8; ++i) {
            const float a = kPi / 8.0f + float(i) * kPi / 4.0f;
            p.push_back(c + h * (r / l.y * grow * std::cos(a)) + k * (r * grow * std::sin(a)));
        }
        append_polygon(convex_hull(p), floor, out);
    }
    for (const Box& b : casters.boxes) {
        Polygon p;
        const glm::vec3 half = b.half_extents + glm::vec3(casters.reach);
        for (int i = 0; i < 8; ++i)
            p.push_back(project(b.center + glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1) * half));
        append_polygon(convex_hull(p), floor, out);
    }
}

} // namespace tribbles
