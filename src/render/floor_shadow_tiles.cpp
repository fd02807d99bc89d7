#include "render/floor_shadow_tiles.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

namespace {

// A polygon in pixels, at most the triangle's 3 corners and 2 crossings.
struct ScreenPolygon {
    glm::vec2 p[8];
    int count = 0;
};

// The world triangle's part in front of GL's near plane (z + w >= 0, where
// w > 0), projected to pixels of a width x height viewport.
ScreenPolygon project_triangle(const glm::mat4& view_projection, const glm::vec3& a, const glm::vec3& b,
                               const glm::vec3& c, int width, int height) {
    const glm::vec4 clip[3] = {view_projection * glm::vec4(a, 1.0f), view_projection * glm::vec4(b, 1.0f),
                               view_projection * glm::vec4(c, 1.0f)};
    ScreenPolygon out;
    const auto add = [&](const glm::vec4& q) {
        const float w = std::max(q.w, 1e-6f);
        out.p[out.count++] = glm::vec2((q.x / w * 0.5f + 0.5f) * float(width), (q.y / w * 0.5f + 0.5f) * float(height));
    };
    for (int i = 0; i < 3; ++i) {
        const glm::vec4 &p = clip[i], &q = clip[(i + 1) % 3];
        const float dp = p.z + p.w, dq = q.z + q.w;
        if (dp >= 0) add(p);
        if ((dp < 0) != (dq < 0)) add(p + (q - p) * (dp / (dp - dq)));
    }
    return out;
}

// The x extent of the polygon within rows [y0, y1]: its edges clipped to the band.
bool band_extent(const ScreenPolygon& s, float y0, float y1, float* lo, float* hi) {
    *lo = 1e30f, *hi = -1e30f;
    for (int i = 0; i < s.count; ++i) {
        glm::vec2 a = s.p[i], b = s.p[(i + 1) % s.count];
        if (a.y > b.y) std::swap(a, b);
        if (b.y < y0 || a.y > y1) continue;
        const float dy = b.y - a.y;
        const float ta = dy > 0 ? std::max(0.0f, (y0 - a.y) / dy) : 0.0f, tb = dy > 0 ? std::min(1.0f, (y1 - a.y) / dy) : 1.0f;
        const float xa = a.x + (b.x - a.x) * ta, xb = a.x + (b.x - a.x) * tb;
        *lo = std::min({*lo, xa, xb}), *hi = std::max({*hi, xa, xb});
    }
    return *lo <= *hi;
}

int pixel(float v, int size) { return int(std::floor(std::clamp(v, -2.0f, float(size) + 2.0f))); }

} // namespace

PixelRect triangle_pixel_rect(const glm::mat4& view_projection, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c, int width, int height) {
    const ScreenPolygon s = project_triangle(view_projection, a, b, c, width, height);
    if (s.count == 0) return PixelRect{};
    float lo_x = 1e30f, lo_y = 1e30f, hi_x = -1e30f, hi_y = -1e30f;
    for (int i = 0; i < s.count; ++i) {
        lo_x = std::min(lo_x, s.p[i].x), hi_x = std::max(hi_x, s.p[i].x);
        lo_y = std::min(lo_y, s.p[i].y), hi_y = std::max(hi_y, s.p[i].y);
    }
    PixelRect r{std::max(0, pixel(lo_x, width) - 1), std::max(0, pixel(lo_y, height) - 1),
                std::min(width, pixel(hi_x, width) + 2), std::min(height, pixel(hi_y, height) + 2)};
    return r.empty() ? PixelRect{} : r;
}

void mark_floor_shadow_tiles(const MeshData& footprints, const glm::mat4& view_projection, int width, int height,
                             ScreenTiles* tiles) {
    tiles->reset(width, height, kFloorShadowTile);
    const auto& v = footprints.vertices;
    const auto& i = footprints.indices;
    for (std::size_t k = 0; k + 2 < i.size(); k += 3) {
        const PixelRect bound = triangle_pixel_rect(view_projection, v[i[k]].position, v[i[k + 1]].position,
                                                    v[i[k + 2]].position, width, height);
        if (bound.empty()) continue;
        const ScreenPolygon s =
            project_triangle(view_projection, v[i[k]].position, v[i[k + 1]].position, v[i[k + 2]].position, width, height);
        // Row band by row band of tiles: the triangle's own x extent there,
        // a pixel wider each side (a diagonal's bound marks far fewer tiles).
        for (int y0 = bound.y0 / kFloorShadowTile * kFloorShadowTile; y0 < bound.y1; y0 += kFloorShadowTile) {
            float lo, hi;
            if (!band_extent(s, float(y0 - 1), float(y0 + kFloorShadowTile + 1), &lo, &hi)) continue;
            tiles->mark({std::max(bound.x0, pixel(lo, width) - 1), y0, std::min(bound.x1, pixel(hi, width) + 2),
                         std::min(y0 + kFloorShadowTile, bound.y1)});
        }
    }
}

} // namespace tribbles
