// Draws the room's floor and walls, normal-mapped with the sine relief
// generated at start-up (material/sine_relief.h, mipmapped; the walls' copy
// laid out as staggered bricks), one program per material, lit per pixel
// under the shadow-mapped light; and draws the walls depth-only into the shadow map.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gfx/gpu_mesh.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"
#include "render/frame_view.h"
#include "render/floor_footprints.h"
#include "render/floor_shadow_tiles.h"
#include "render/render_tunables.h"
#include "render/room_mesh.h"
#include "scene/room.h"

namespace tribbles {

struct RoomPassDesc {
    std::string shader_dir;
    const Room* room = nullptr;
    std::vector<std::string> receiver_defines; // shadow_receiver_defines() for the lit program
    bool shadow_reach = false; // render.room_shadow_reach: patches no shadow reaches skip the lookup
    // render.floor_footprints: the floor's lookup only inside the casters'
    // footprints (render/floor_footprints.h); needs the stencil to itself.
    bool floor_footprints = false;
    // render.floor_shadow_tiles: the same by screen tiles (render/floor_shadow_tiles.h).
    bool floor_tiles = false;
};

class ShadowPass;

class RoomPass {
public:
    bool init(const RoomPassDesc& desc, std::string* error);
    // Main pass into `target`, drawn with it as it is. Each patch of the room
    // is drawn by how it meets the light: turned away (no direct light, no
    // shadow lookup), toward it where no caster's shadow in `shadow`'s map
    // can reach (no lookup; only with render.room_shadow_reach, else a face
    // is one patch), or toward it with the lookup.
    void draw(const FrameView& view, const ShadowPass& shadow, const ShadowTunables& tunables,
              const gl::PassState& target, RenderCounters* counters);
    // Into the shadow map with the caster state `target`: the walls, depth only.
    void draw_depth(const gl::PassState& target, const glm::mat4& light_view_projection,
                    RenderCounters* counters) const;

private:
    enum Material { kFloor, kWalls, kMaterialCount };
    // How a patch meets the light: room.frag's ROOM_LIGHT.
    enum Light { kAway, kUnshadowed, kShadowed, kLightCount };
    // One glMultiDrawElements: refilled each frame within the capacity for every patch.
    struct Batch {
        std::vector<GLsizei> counts;
        std::vector<const void*> offsets;
        void add(std::uint32_t first); // a patch's indices, joined to the last run when they follow it
    };
    // Fills batches_ for this frame's light and casters.
    void sort_patches(const FrameView& view, const ShadowPass& shadow, const ShadowTunables& tunables);
    // The floor's patches toward the light: its footprints with the lookup,
    // marking the stencil, then the rest without it (render.floor_footprints).
    void draw_floor_by_footprints(const Batch& floor, const gl::PassState& target, RenderCounters* counters);
    // The same by screen tiles, the floor drawn whole under scissors
    // (render.floor_shadow_tiles).
    void draw_floor_by_tiles(const Batch& floor, const FrameView& view, const gl::PassState& target,
                             RenderCounters* counters);

    bool shadow_reach_ = true;
    gl::Program programs_[kMaterialCount][kLightCount]; // room.frag, ROOM_FLOOR for the floor
    gl::Texture relief_[kMaterialCount];  // rgb: tangent-space normal, a: height
    std::vector<RoomMeshPatch> patches_;
    Batch batches_[kMaterialCount][kLightCount];
    ShadowCasters casters_;               // boxes: the walls; spheres: refilled each frame
    ShadowReach reach_;
    gl::Program depth_program_;
    gl::GpuMesh mesh_;
    bool floor_footprints_ = false;
    bool floor_tiles_ = false;
    ScreenTiles tiles_;               // reused: where the floor's shadow can fall
    std::vector<PixelRect> rects_;
    FloorTop floor_top_;
    MeshData footprints_;          // refilled each frame
    gl::GpuMesh footprint_mesh_;
    GLint depth_matrix_ = -1;         // u_caster_view_projection in depth_program_
    GLsizei wall_first_index_ = 0;    // the floor's indices come first; the walls cast
};

} // namespace tribbles
