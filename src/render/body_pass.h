// Draws the tribbles' opaque bodies: one instanced draw of a cube-sphere for
// every visible body, skipping those outside the view frustum.
#pragma once
#include <string>
#include <vector>

#include "gfx/gpu_mesh.h"
#include "gfx/shader.h"
#include "render/frame_view.h"

namespace tribbles {

struct BodyPass {
    gl::Program program;
    gl::GpuMesh sphere;
    gl::Buffer instances;           // per-instance data, refilled each frame
    std::vector<float> staging;     // reused host copy (no per-frame allocation)
    bool cull = true;               // cull.enabled
    float radius_scale = 1.0f;      // drawn radius / physics radius (the fur's core)

    bool init(const std::string& shader_dir, bool cull_enabled, float radius_scale, std::string* error);
    void draw(const FrameView& view, RenderCounters* counters);
};

} // namespace tribbles
