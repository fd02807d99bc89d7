#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

#include "scene/mesh_data.h"

using namespace tribbles;

TEST(CubeSphere, VerticesLieOnTheUnitSphere) {
    const MeshData m = make_cube_sphere(8);
    EXPECT_EQ(m.vertices.size(), 6u * 9 * 9);
    EXPECT_EQ(m.indices.size(), 6u * 8 * 8 * 6);
    for (const Vertex& v : m.vertices) {
        ASSERT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
        ASSERT_NEAR(glm::dot(v.normal, v.position), 1.0f, 1e-5f);
        ASSERT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-5f);
    }
}

TEST(CubeSphere, TrianglesFaceOutward) {
    const MeshData m = make_cube_sphere(6);
    for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        const glm::vec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
                        c = m.vertices[m.indices[i + 2]].position;
        ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "triangle " << i / 3;
    }
}

TEST(CubeSphere, IsClosedWithoutCracks) {
    // Every edge, keyed by rounded end positions, is used by exactly two triangles.
    const MeshData m = make_cube_sphere(5);
    auto key = [](const glm::vec3& p) {
        return std::make_tuple(std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5));
    };
    std::map<std::pair<decltype(key({})), decltype(key({}))>, int> edges;
    for (std::size_t i = 0; i < m.indices.size(); i += 3)
        for (int e = 0; e < 3; ++e) {
            auto a = key(m.vertices[m.indices[i + e]].position), b = key(m.vertices[m.indices[i + (e + 1) % 3]].position);
            if (b < a) std::swap(a, b);
            ++edges[{a, b}];
        }
    for (const auto& [edge, count] : edges) ASSERT_EQ(count, 2);
}

TEST(CubeSphere, CellsHaveSimilarArea) {
    // No pinching: the largest triangle is at most 2x the smallest.
    const MeshData m = make_cube_sphere(16);
    float smallest = 1e9f, largest = 0;
    for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        const glm::vec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
                        c = m.vertices[m.indices[i + 2]].position;
        const float area = glm::length(glm::cross(b - a, c - a));
        smallest = std::min(smallest, area);
        largest = std::max(largest, area);
    }
    EXPECT_LT(largest / smallest, 2.0f);
}

TEST(Box, FacesPointOutwardWithRightHandedTangents) {
    MeshData m;
    append_box(m, Box{{1, 2, 3}, {0.5f, 1, 2}}, 1.0f);
    ASSERT_EQ(m.vertices.size(), 24u);
    for (std::size_t i = 0; i < m.indices.size(); i += 3) {
        const Vertex &a = m.vertices[m.indices[i]], &b = m.vertices[m.indices[i + 1]], &c = m.vertices[m.indices[i + 2]];
        EXPECT_GT(glm::dot(glm::cross(b.position - a.position, c.position - a.position), a.normal), 0.0f);
    }
    for (const Vertex& v : m.vertices) EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-6f);
}
