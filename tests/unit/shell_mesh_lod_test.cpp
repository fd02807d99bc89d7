// Shell tessellation by screen size (fur/shell_mesh_lod.h): the sag bound
// holds for the real cube-sphere meshes, and the level chosen keeps a
// tribble's silhouette within the error asked.
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/geometric.hpp>

#include "fur/shell_mesh_lod.h"
#include "scene/mesh_data.h"

using namespace tribbles;

namespace {

// The deepest any point of the mesh's flat triangles lies inside the unit sphere.
float measured_sag(int subdivisions) {
    const MeshData m = make_cube_sphere(subdivisions);
    float worst = 0;
    constexpr int kSteps = 12;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                        c = m.vertices[m.indices[t + 2]].position;
        for (int i = 0; i <= kSteps; ++i)
            for (int j = 0; i + j <= kSteps; ++j) {
                const float u = float(i) / kSteps, v = float(j) / kSteps;
                worst = std::max(worst, 1.0f - glm::length(a + (b - a) * u + (c - a) * v));
            }
    }
    return worst;
}

} // namespace

TEST(ShellMeshLod, SagBoundHoldsAndIsTightForEveryLevel) {
    for (int n : kShellMeshLevels) {
        const float measured = measured_sag(n), bound = cube_sphere_sag(n);
        EXPECT_LE(measured, bound) << n << " quads per edge";
        EXPECT_GE(measured, 0.5f * bound) << n << " quads per edge: the bound wastes triangles";
    }
}

TEST(ShellMeshLod, LevelKeepsTheSilhouetteWithinTheErrorAsked) {
    for (float error : {0.25f, 1.0f, 2.0f})
        for (float radius = 0.5f; radius < 2000; radius *= 1.3f) {
            const int level = shell_mesh_level(radius, error);
            ASSERT_GE(level, 0);
            ASSERT_LT(level, kShellMeshLevelCount);
            if (level > 0) {
                EXPECT_LE(cube_sphere_sag(kShellMeshLevels[level]) * radius, error);
            }
            // The coarsest that fits: the next coarser would not.
            if (level + 1 < kShellMeshLevelCount) {
                EXPECT_GT(cube_sphere_sag(kShellMeshLevels[level + 1]) * radius, error) << radius;
            }
        }
}

TEST(ShellMeshLod, NearTribblesGetTheFinestAndFarOnesCoarser) {
    EXPECT_EQ(shell_mesh_level(300, 1.0f), 0);
    EXPECT_EQ(shell_mesh_level(3, 1.0f), kShellMeshLevelCount - 1);
    EXPECT_GT(shell_mesh_level(30, 1.0f), shell_mesh_level(60, 1.0f));
    EXPECT_EQ(shell_mesh_level(3, 0.0f), 0); // 0: the saving off
}
