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
#include "scene/room.h"

namespace tribbles {

struct RoomPassDesc {
    std::string shader_dir;
    const Room* room = nullptr;
    std::vector<std::string> receiver_defines; // shadow_receiver_defines() for the lit program
};

class RoomPass {
public:
    bool init(const RoomPassDesc& desc, std::string* error);
    // Main pass into `target`, drawn with it as it is.
    void draw(const gl::PassState& target, RenderCounters* counters) const;
    // Into the shadow map with the caster state `target`: the walls, depth only.
    void draw_depth(const gl::PassState& target, const glm::mat4& light_view_projection,
                    RenderCounters* counters) const;

private:
    enum { kFloor, kWalls, kMaterialCount };
    struct Material {
        gl::Program program;          // room.frag, with ROOM_FLOOR for the floor
        gl::Texture relief;           // rgb: tangent-space normal, a: height
        GLsizei first = 0, count = 0; // its range of mesh_'s indices
    };
    Material materials_[kMaterialCount];
    gl::Program depth_program_;
    gl::GpuMesh mesh_;
    GLint depth_matrix_ = -1;         // u_caster_view_projection in depth_program_
    GLsizei wall_first_index_ = 0;    // the floor's indices come first; the walls cast
};

} // namespace tribbles
