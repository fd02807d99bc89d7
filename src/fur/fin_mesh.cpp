#include "fur/fin_mesh.h"

#include <glm/geometric.hpp>

namespace tribbles {

int fin_strip(int face, int direction, int line, int subdivisions) {
    return (face * 2 + direction) * (subdivisions + 1) + line;
}

int fin_strip_count(int subdivisions) { return 6 * 2 * (subdivisions + 1); }

int fin_face_vertices(int subdivisions) { return 2 * subdivisions * (subdivisions + 1) * 4; }

MeshData make_fin_mesh(int subdivisions) {
    const int n = subdivisions;
    MeshData mesh;
    mesh.vertices.reserve(std::size_t(6 * fin_face_vertices(n)));
    for (int face = 0; face < 6; ++face) {
        for (int direction = 0; direction < 2; ++direction) {
            for (int line = 0; line <= n; ++line) {
                const float strip = float(fin_strip(face, direction, line, n));
                for (int k = 0; k < n; ++k) {
                    // (s, t) of the edge's ends: along s at t = line / n, or the transpose.
                    const float along0 = float(k) / n, along1 = float(k + 1) / n, across = float(line) / n;
                    const glm::vec3 a = direction == 0 ? cube_sphere_point(face, along0, across)
                                                       : cube_sphere_point(face, across, along0);
                    const glm::vec3 b = direction == 0 ? cube_sphere_point(face, along1, across)
                                                       : cube_sphere_point(face, across, along1);
                    const glm::vec3 pa = glm::normalize(a), pb = glm::normalize(b);
                    const glm::vec3 middle = glm::normalize(pa + pb);
                    const glm::vec3 fin_normal = glm::normalize(glm::cross(pb - pa, middle));
                    const glm::vec4 tangent(middle, strip);
                    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
                    mesh.vertices.push_back({pa, fin_normal, tangent, {along0, 0.0f}});
                    mesh.vertices.push_back({pb, fin_normal, tangent, {along1, 0.0f}});
                    mesh.vertices.push_back({pb, fin_normal, tangent, {along1, 1.0f}});
                    mesh.vertices.push_back({pa, fin_normal, tangent, {along0, 1.0f}});
                    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
                }
            }
        }
    }
    return mesh;
}

} // namespace tribbles
