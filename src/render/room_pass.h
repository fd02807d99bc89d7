// Draws the room's floor and walls, normal-mapped with the sine relief
// generated at start-up (material/sine_relief.h, mipmapped), lit per pixel
// under the shadow-mapped light; and draws the walls depth-only into the shadow map.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gfx/gpu_mesh.h"
#include "gfx/shader.h"
#include "render/frame_view.h"
#include "scene/room.h"

namespace tribbles {

struct RoomPass {
    gl::Program program, depth_program;
    gl::GpuMesh mesh;
    gl::Texture relief;      // rgb: tangent-space normal, a: height
    GLint depth_matrix = -1; // u_caster_view_projection in depth_program
    GLsizei wall_first_index = 0; // the floor's indices come first; the walls cast

    // `receiver_defines`: shadow_receiver_defines() for the lit program.
    bool init(const std::string& shader_dir, const Room& room, const std::vector<std::string>& receiver_defines,
              std::string* error);
    void draw(RenderCounters* counters) const;
    // Into the bound shadow map (ShadowPass::begin): the walls, depth only.
    void draw_depth(const glm::mat4& light_view_projection, RenderCounters* counters) const;
};

} // namespace tribbles
