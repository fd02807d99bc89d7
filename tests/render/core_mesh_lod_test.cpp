// The cores' tessellation by screen size (render/body_pass.h): every core
// gets the coarsest cube-sphere whose triangles sag within kCoreMeshErrorPx
// of the round one, large cores the finest, tiny ones the coarsest.
#include <gtest/gtest.h>

#include "fur/shell_mesh_lod.h"
#include "render/body_pass.h"

using namespace tribbles;

TEST(CoreMeshLod, CoarsestMeshWithinHalfAPixel) {
    int previous = kCoreMeshLevelCount - 1;
    for (float radius_px = 0.5f; radius_px < 2000.0f; radius_px *= 1.05f) {
        const int level = core_mesh_level(radius_px);
        ASSERT_GE(level, 0);
        ASSERT_LT(level, kCoreMeshLevelCount);
        // Coarser levels are taken only while they keep the error.
        if (level > 0) {
            EXPECT_LE(cube_sphere_sag(kCoreMeshLevels[level]) * radius_px, kCoreMeshErrorPx) << radius_px;
        }
        // And the next coarser one would not.
        if (level + 1 < kCoreMeshLevelCount) {
            EXPECT_GT(cube_sphere_sag(kCoreMeshLevels[level + 1]) * radius_px, kCoreMeshErrorPx) << radius_px;
        }
        EXPECT_LE(level, previous) << "a larger core got a coarser mesh at " << radius_px << " px";
        previous = level;
    }
    EXPECT_EQ(core_mesh_level(300.0f), 0);                      // near: the finest
    EXPECT_EQ(core_mesh_level(5.0f), kCoreMeshLevelCount - 1); // a speck: the coarsest
}
