// Where on the floor a shadow can fall this frame, as triangles on it. Seen
// along the directional light, a caster can darken the floor only inside its
// outline's prism widened by the lookup filter's reach (room_shadow_reach.h):
// a tribble's sphere gives an ellipse on the floor, a wall's box (grown by
// the reach) the hull of its corners projected along the light. RoomPass
// draws these regions with the shadow lookup, marking the stencil, and then
// the floor without it where nothing was marked: the same pixels, with the
// taps only where a shadow can be (render.floor_footprints).
#pragma once
#include <vector>

#include <glm/vec2.hpp>

#include "render/room_shadow_reach.h"
#include "scene/mesh_data.h"

namespace tribbles {

// The floor's walkable top: the plane y = height over [min, max] in x and z,
// and one of its vertices (its normal and tangent frame, and uv mapping:
// uv = (p . tangent, p . (normal x tangent)) * uv_per_metre, as append_box).
struct FloorTop {
    float height = 0;
    glm::vec2 min{0.0f}, max{0.0f}; // x, z
    Vertex vertex{};
    float uv_per_metre = 1;
};

// Replaces `out`'s triangles with the footprints of `casters` on `floor`,
// clipped to it, front faces up. None when the light is not above the floor.
void floor_footprints(const ShadowCasters& casters, const FloorTop& floor, MeshData* out);

} // namespace tribbles
