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
    // Main pass into `target`, drawn with it as it is. `light_direction`
    // (unit, toward the light) sorts the faces by how they meet the light:
    // those turned away are drawn without direct light and its shadow lookup.
    void draw(const glm::vec3& light_direction, const gl::PassState& target, RenderCounters* counters);
    // Into the shadow map with the caster state `target`: the walls, depth only.
    void draw_depth(const gl::PassState& target, const glm::mat4& light_view_projection,
                    RenderCounters* counters) const;

private:
    enum Material { kFloor, kWalls, kMaterialCount };
    // How a face meets the light: room.frag's ROOM_LIGHT.
    enum Light { kAway, kUnshadowed, kShadowed, kLightCount };
    struct Face {
        glm::vec3 normal;
        Material material;
        GLsizei first; // its kIndicesPerFace indices in mesh_
    };
    // One glMultiDrawElements: refilled each frame within the capacity for every face.
    struct Batch {
        std::vector<GLsizei> counts;
        std::vector<const void*> offsets;
    };

    gl::Program programs_[kMaterialCount][kLightCount]; // room.frag, ROOM_FLOOR for the floor
    gl::Texture relief_[kMaterialCount];  // rgb: tangent-space normal, a: height
    std::vector<Face> faces_;
    Batch batches_[kMaterialCount][kLightCount];
    gl::Program depth_program_;
    gl::GpuMesh mesh_;
    GLint depth_matrix_ = -1;         // u_caster_view_projection in depth_program_
    GLsizei wall_first_index_ = 0;    // the floor's indices come first; the walls cast
};

} // namespace tribbles
