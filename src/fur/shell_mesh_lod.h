// Shell tessellation by screen size. llvmpipe shades a 4x4 block for every
// triangle that touches it, and sets every triangle up on one thread, so a
// far tribble's shells at the near tribble's tessellation cost many times
// their pixels (a 30-pixel tribble at 10 quads per cube edge has
// one-pixel triangles). A tribble gets the coarsest cube-sphere whose
// silhouette stays within `fur.mesh_error_px` pixels of the round one.
#pragma once

namespace tribbles {

// The tessellations the fur pass builds (quads per cube edge), finest first.
constexpr int kShellMeshLevels[] = {10, 6, 4, 3, 2};
constexpr int kShellMeshLevelCount = int(sizeof(kShellMeshLevels) / sizeof(kShellMeshLevels[0]));

// How far inside the unit sphere the flat triangles of a cube-sphere with
// this many quads per cube edge reach, at most (an upper bound, tested
// against the mesh in tests/unit/shell_mesh_lod_test.cpp).
float cube_sphere_sag(int subdivisions);

// The level (index into kShellMeshLevels) for a sphere of `radius_px`
// pixels on screen: the coarsest whose sag is within `max_error_px`.
// max_error_px <= 0: always the finest.
int shell_mesh_level(float radius_px, float max_error_px);

} // namespace tribbles
