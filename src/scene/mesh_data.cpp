#include "scene/mesh_data.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {

void append_box(MeshData& mesh, const Box& box, float uv_per_metre) {
    // Per face: outward normal, and the two in-plane axes (u, v) with u x v = n.
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const Face& f : faces) {
        const std::uint32_t base = std::uint32_t(mesh.vertices.size());
        const glm::vec3 e = box.half_extents;
        const glm::vec3 center = box.center + f.n * e;
        const float su = std::fabs(glm::dot(f.u, e)), sv = std::fabs(glm::dot(f.v, e));
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            const glm::vec3 p = center + f.u * (c[0] * su) + f.v * (c[1] * sv);
            // uv from world position projected on the face axes: walls and
            // floor share one texel density and neighbouring boxes line up.
            const glm::vec2 uv(glm::dot(p, f.u) * uv_per_metre, glm::dot(p, f.v) * uv_per_metre);
            mesh.vertices.push_back({p, f.n, glm::vec4(f.u, 1.0f), uv});
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    }
}

namespace {
// The six cube faces in the order make_cube_sphere emits them, each with two
// axes spanning it (u x v = face normal).
struct CubeFace {
    glm::vec3 n, u, v;
};
CubeFace cube_face(int face) {
    static const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 n = normals[face];
    const glm::vec3 u = std::fabs(n.y) > 0.5f ? glm::vec3(1, 0, 0) * n.y : glm::cross(glm::vec3(0, 1, 0), n);
    return {n, u, glm::cross(n, u)};
}
} // namespace

glm::vec3 cube_sphere_point(int face, float s, float t) {
    const CubeFace f = cube_face(face);
    const glm::vec3 c = f.n + f.u * (2.0f * s - 1.0f) + f.v * (2.0f * t - 1.0f);
    // Equal-area-ish cube-to-sphere map (the "spherified cube").
    const glm::vec3 c2 = c * c;
    return {c.x * std::sqrt(1 - c2.y / 2 - c2.z / 2 + c2.y * c2.z / 3),
            c.y * std::sqrt(1 - c2.z / 2 - c2.x / 2 + c2.z * c2.x / 3),
            c.z * std::sqrt(1 - c2.x / 2 - c2.y / 2 + c2.x * c2.y / 3)};
}

MeshData make_cube_sphere(int subdivisions) {
    const int n = std::max(1, subdivisions);
    MeshData mesh;
    for (int face = 0; face < 6; ++face) {
        const std::uint32_t base = std::uint32_t(mesh.vertices.size());
        for (int j = 0; j <= n; ++j) {
            for (int i = 0; i <= n; ++i) {
                const glm::vec2 st(float(i) / n, float(j) / n);
                const glm::vec3 normal = glm::normalize(cube_sphere_point(face, st.x, st.y));
                // Tangent along the longitude direction where it exists; any
                // perpendicular works for the shading that uses it.
                glm::vec3 t = glm::cross(glm::vec3(0, 1, 0), normal);
                if (glm::dot(t, t) < 1e-8f) t = glm::vec3(1, 0, 0);
                mesh.vertices.push_back({normal, normal, glm::vec4(glm::normalize(t), 1.0f), st});
            }
        }
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                const std::uint32_t a = base + std::uint32_t(j * (n + 1) + i), b = a + 1,
                                    c = a + std::uint32_t(n + 1), d = c + 1;
                for (std::uint32_t k : {a, b, d, a, d, c}) mesh.indices.push_back(k);
            }
        }
    }
    return mesh;
}

} // namespace tribbles
