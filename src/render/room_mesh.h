// The room's boxes as one mesh cut into patches: every face of append_box's
// split into a grid of cells at most `patch_metres` on a side (the positions
// and uv the face had, so the pixels are the face's), each cell one patch
// that RoomPass lights on its own (render/room_shadow_reach.h). The floor's
// top comes first, then the rest of the floor slab, then the walls.
#pragma once
#include <cstdint>
#include <vector>

#include "render/room_shadow_reach.h"
#include "scene/mesh_data.h"

namespace tribbles {

constexpr int kIndicesPerPatch = 6; // two triangles

struct RoomMeshPatch {
    RoomPatch corners;
    glm::vec3 normal;
    int box;            // index into the boxes given (0: the floor slab)
    bool floor_top;     // the floor's walkable top (its own material)
    std::uint32_t first; // its kIndicesPerPatch indices in mesh.indices
};

struct RoomMesh {
    MeshData mesh;
    std::vector<RoomMeshPatch> patches;
    std::uint32_t wall_first_index = 0; // indices before this are the floor slab's
};

RoomMesh make_room_mesh(const std::vector<Box>& boxes, float uv_per_metre, float patch_metres);

} // namespace tribbles
