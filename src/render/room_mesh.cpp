#include "render/room_mesh.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace tribbles {
namespace {

constexpr int kFaces = 6, kFloorTopFace = 2; // append_box's order: +x, -x, +y, ...

Vertex lerp(const Vertex& a, const Vertex& b, float t) {
    Vertex v = a;
    v.position = glm::mix(a.position, b.position, t);
    v.uv = glm::mix(a.uv, b.uv, t);
    return v;
}

// Face `face` of `box` (append_box's four corners (-,-) (+,-) (+,+) (-,+) in
// its u, v) as a grid of cells.
void append_face_grid(RoomMesh& out, const Box& box, int box_index, int face, float uv_per_metre, float patch_metres) {
    MeshData one;
    append_box(one, box, uv_per_metre);
    const Vertex* c = &one.vertices[std::size_t(face) * 4];
    const float u_len = glm::distance(c[0].position, c[1].position), v_len = glm::distance(c[0].position, c[3].position);
    const int nu = std::max(1, int(std::ceil(u_len / patch_metres))), nv = std::max(1, int(std::ceil(v_len / patch_metres)));
    MeshData& m = out.mesh;
    const auto base = std::uint32_t(m.vertices.size());
    for (int j = 0; j <= nv; ++j) {
        const float t = float(j) / float(nv);
        const Vertex left = lerp(c[0], c[3], t), right = lerp(c[1], c[2], t);
        for (int i = 0; i <= nu; ++i) m.vertices.push_back(lerp(left, right, float(i) / float(nu)));
    }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t a = base + std::uint32_t(j * (nu + 1) + i), b = a + 1, d = a + std::uint32_t(nu + 1), e = d + 1;
            RoomMeshPatch p{{m.vertices[a].position, m.vertices[b].position, m.vertices[e].position, m.vertices[d].position},
                            c[0].normal, box_index, box_index == 0 && face == kFloorTopFace,
                            std::uint32_t(m.indices.size())};
            out.patches.push_back(p);
            for (std::uint32_t k : {a, b, e, a, e, d}) m.indices.push_back(k); // as append_box: 0 1 2, 0 2 3
        }
}

} // namespace

RoomMesh make_room_mesh(const std::vector<Box>& boxes, float uv_per_metre, float patch_metres) {
    RoomMesh out;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
        if (b == 0) append_face_grid(out, boxes[b], 0, kFloorTopFace, uv_per_metre, patch_metres);
        for (int f = 0; f < kFaces; ++f)
            if (b != 0 || f != kFloorTopFace) append_face_grid(out, boxes[b], int(b), f, uv_per_metre, patch_metres);
        if (b == 0) out.wall_first_index = std::uint32_t(out.mesh.indices.size());
    }
    return out;
}

} // namespace tribbles
