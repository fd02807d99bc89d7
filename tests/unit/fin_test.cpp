// Fins (fur/fin_mesh.h, fur/fin_texture.h): each fin stands on a grid edge
// with its normal across the edge and the surface, and its texture is the
// side view of the very hairs of the seeded layout within its band.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "fur/fin_mesh.h"
#include "fur/fin_texture.h"
#include "fur/hair_layout.h"

using namespace tribbles;

TEST(FinMesh, AQuadOnEveryGridEdgeWithItsNormalAcrossTheEdge) {
    const int n = 4;
    const MeshData m = make_fin_mesh(n);
    ASSERT_EQ(int(m.vertices.size()), 6 * fin_face_vertices(n));
    ASSERT_EQ(m.indices.size(), m.vertices.size() / 4 * 6);
    for (std::size_t q = 0; q < m.vertices.size(); q += 4) {
        const Vertex& a = m.vertices[q];
        const Vertex& b = m.vertices[q + 1];
        EXPECT_NEAR(glm::length(a.position), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(a.normal, b.position - a.position), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(a.normal, glm::vec3(a.tangent)), 0.0f, 1e-5f);
        // The four corners: the edge at the core, then at the tips.
        EXPECT_EQ(a.uv.y, 0.0f);
        EXPECT_EQ(m.vertices[q + 2].uv.y, 1.0f);
        EXPECT_EQ(m.vertices[q + 3].position, a.position);
        EXPECT_LT(a.tangent.w, float(fin_strip_count(n)));
    }
}

// A side-view texel is opaque exactly where some hair within the band of
// its grid line (half a cell each side, on its face) reaches that height.
TEST(FinTexture, ShowsTheLayoutsHairsWithinItsBand) {
    HairLayoutDesc d;
    d.size = 64;
    const HairLayout layout = generate_hair_layout(d);
    const int n = 4, height = 16;
    const FinTexture fins = make_fin_texture(layout, n, height, 0.4f);
    ASSERT_EQ(fins.layers, fin_strip_count(n));
    const int cell = d.size / n;
    int opaque = 0, checked = 0;
    for (int face : {0, 3})
        for (int direction : {0, 1})
            for (int line : {0, 2, n}) {
                const int layer = fin_strip(face, direction, line, n);
                for (int x = 0; x < d.size; x += 3)
                    for (int r = 0; r < height; r += 5) {
                        const float h = (r + 0.5f) / height;
                        bool reaches = false;
                        for (int y = std::max(0, line * cell - cell / 2); y < std::min(d.size, line * cell + cell / 2); ++y) {
                            const int tx = direction ? y : x, ty = direction ? x : y;
                            const float s = layout.texels[((std::size_t(face) * d.size + ty) * d.size + tx) * 4] / 65535.0f;
                            reaches = reaches || s > h;
                        }
                        const int alpha = fins.texels[((std::size_t(layer) * height + r) * fins.width + x) * 4];
                        EXPECT_EQ(alpha > 0, reaches) << "face " << face << " line " << line << " x " << x << " h " << h;
                        opaque += alpha > 0;
                        ++checked;
                    }
            }
    // Roots are dense and tips sparse: the fins are neither empty nor solid.
    EXPECT_GT(opaque, checked / 4);
    EXPECT_LT(opaque, checked);
}
