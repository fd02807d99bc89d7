// Where on the screen a shadow can fall on the floor this frame, as whole
// screen tiles: every floor footprint (render/floor_footprints.h) projected
// and its pixel bound marked. RoomPass draws the floor's lit face with the
// shadow lookup inside the marked tiles and without it in the rest, each
// part under scissor rectangles on tile edges (render.floor_shadow_tiles).
// Unlike drawing the footprints themselves, the floor keeps its triangles:
// no new edge cuts llvmpipe's 4x4 blocks, and a tile edge, a multiple of 4
// pixels, leaves no block shaded by both parts.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "fur/fur_screen_tiles.h"
#include "scene/mesh_data.h"

namespace tribbles {

// Tile side in pixels (a multiple of llvmpipe's 4x4 blocks and 16x16
// rasteriser steps): 32 keeps the rectangles few and the shadowed part
// within about 32 pixels of the footprints.
constexpr int kFloorShadowTile = 32;

// The pixels of a width x height viewport the world triangle a, b, c can
// cover under view_projection (perspective): its part in front of the near
// plane projected, one pixel wider each side; empty when none of it is in
// front or it lies off screen.
PixelRect triangle_pixel_rect(const glm::mat4& view_projection, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c, int width, int height);

// Marks on `tiles` (reset to the width x height viewport) every pixel
// rectangle of the footprint triangles.
void mark_floor_shadow_tiles(const MeshData& footprints, const glm::mat4& view_projection, int width, int height,
                             ScreenTiles* tiles);

} // namespace tribbles
