// Draws the room's floor and walls with per-pixel Blinn-Phong lighting from
// the directional light.
#pragma once
#include <string>

#include "gfx/gpu_mesh.h"
#include "gfx/shader.h"
#include "render/frame_view.h"
#include "scene/room.h"

namespace tribbles {

struct RoomPass {
    gl::Program program;
    gl::GpuMesh mesh;

    bool init(const std::string& shader_dir, const Room& room, std::string* error);
    void draw(RenderCounters* counters) const;
};

} // namespace tribbles
