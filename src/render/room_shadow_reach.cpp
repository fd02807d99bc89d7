#include "render/room_shadow_reach.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "light/light_basis.h"

namespace tribbles {
namespace {

constexpr float kSafety = 0.005f; // metres on top of the filter's reach

glm::vec2 perp(const glm::vec2& d) { return {-d.y, d.x}; }

float cross(const glm::vec2& a, const glm::vec2& b) { return a.x * b.y - a.y * b.x; }

float segment_distance(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::distance(p, a + ab * t);
}

// Distance from p to the convex quad q (0 inside it).
float quad_distance(const glm::vec2& p, const std::array<glm::vec2, 4>& q) {
    bool all_left = true, all_right = true;
    float d = INFINITY;
    for (int i = 0; i < 4; ++i) {
        const glm::vec2 &a = q[std::size_t(i)], &b = q[std::size_t((i + 1) % 4)];
        const float c = cross(b - a, p - a);
        all_left = all_left && c >= 0.0f;
        all_right = all_right && c <= 0.0f;
        d = std::min(d, segment_distance(p, a, b));
    }
    return (all_left || all_right) ? 0.0f : d;
}

// Whether the point sets a and b, projected on `axis`, lie more than `gap` apart.
template <std::size_t N, std::size_t M>
bool separated_on(const glm::vec2& axis, const std::array<glm::vec2, N>& a, const std::array<glm::vec2, M>& b,
                  float gap) {
    const float len = glm::length(axis);
    if (!(len > 1e-6f)) return false; // no direction: separates nothing
    const glm::vec2 n = axis / len;
    float a_lo = INFINITY, a_hi = -INFINITY, b_lo = INFINITY, b_hi = -INFINITY;
    for (const glm::vec2& p : a) a_lo = std::min(a_lo, glm::dot(p, n)), a_hi = std::max(a_hi, glm::dot(p, n));
    for (const glm::vec2& p : b) b_lo = std::min(b_lo, glm::dot(p, n)), b_hi = std::max(b_hi, glm::dot(p, n));
    return a_hi + gap < b_lo || b_hi + gap < a_lo;
}

} // namespace

float shadow_filter_reach(const glm::mat4& light_view_projection, int map_size, int pcf, float normal_bias) {
    // An orthographic projection: row i's length is 2 / the window's extent.
    float texel = 0.0f;
    for (int i = 0; i < 2; ++i) {
        const glm::vec3 row(light_view_projection[0][i], light_view_projection[1][i], light_view_projection[2][i]);
        texel = std::max(texel, 2.0f / glm::length(row) / float(std::max(map_size, 1)));
    }
    const float texels = 0.5f * float(pcf) + 2.0f + normal_bias + 1.0f;
    return std::isfinite(texel) ? texels * texel + kSafety : INFINITY;
}

glm::vec2 ShadowReach::project(const glm::vec3& p) const { return {glm::dot(p, right_), glm::dot(p, up_)}; }

void ShadowReach::begin(const ShadowCasters& casters) {
    const LightBasis basis = light_basis(casters.light_direction);
    right_ = basis.right;
    up_ = basis.up;
    reach_ = casters.reach;
    boxes_.clear();
    box_axes_.clear();
    for (const Box& b : casters.boxes) {
        std::array<glm::vec2, 8> corners;
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 s(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
            corners[std::size_t(i)] = project(b.center + s * b.half_extents);
        }
        boxes_.push_back(corners);
        // The outline's edges run along the box's projected edges.
        box_axes_.push_back({perp(project({1, 0, 0})), perp(project({0, 1, 0})), perp(project({0, 0, 1}))});
    }
    spheres_.clear();
    for (const ShadowCasterSphere& s : casters.spheres) spheres_.push_back(glm::vec3(project(s.center), s.radius));
}

bool ShadowReach::may_shade(const RoomPatch& patch, int own_box) const {
    std::array<glm::vec2, 4> q;
    for (int i = 0; i < 4; ++i) q[std::size_t(i)] = project(patch[std::size_t(i)]);
    for (const glm::vec3& s : spheres_)
        if (quad_distance(glm::vec2(s), q) <= s.z + reach_) return true;
    for (std::size_t b = 0; b < boxes_.size(); ++b) {
        if (int(b) == own_box) continue;
        bool apart = false;
        for (const glm::vec2& axis : box_axes_[b]) apart = apart || separated_on(axis, boxes_[b], q, reach_);
        for (int i = 0; i < 4 && !apart; ++i)
            apart = separated_on(perp(q[std::size_t((i + 1) % 4)] - q[std::size_t(i)]), boxes_[b], q, reach_);
        if (!apart) return true;
    }
    return false;
}

} // namespace tribbles
