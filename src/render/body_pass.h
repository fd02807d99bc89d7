// Draws the tribbles' opaque bodies: one instanced draw of a cube-sphere for
// every visible body, skipping those outside the view frustum; and the same
// depth-only from the light into the shadow map, skipping those outside the
// light's frustum.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gfx/gpu_mesh.h"
#include "gfx/shader.h"
#include "render/frame_view.h"

namespace tribbles {

struct Frustum;

struct BodyPass {
    gl::Program program, depth_program;
    GLint depth_matrix = -1;        // u_caster_view_projection in depth_program
    gl::GpuMesh sphere, shadow_sphere; // full detail; coarse for the shadow map
    gl::Buffer instances;           // per-instance data, refilled each frame
    std::vector<float> staging;     // reused host copy (no per-frame allocation)
    bool cull = true;               // cull.enabled
    float radius_scale = 1.0f;      // drawn radius / physics radius (the fur's core)

    // `radius_scale`: drawn radius / physics radius (the fur's core);
    // `receiver_defines`: shadow_receiver_defines() for the lit program.
    bool init(const std::string& shader_dir, bool cull_enabled, float radius_scale,
              const std::vector<std::string>& receiver_defines, std::string* error);
    void draw(const FrameView& view, RenderCounters* counters);
    // Into the bound shadow map (ShadowPass::begin): depth only, from the light.
    // Returns how many bodies it drew; *culled gets how many it skipped.
    int draw_depth(const FrameView& view, const glm::mat4& light_view_projection, RenderCounters* counters,
                   int* culled);

private:
    // Fills `staging` with the bodies inside `frustum` (all when !use_frustum).
    int gather(const FrameView& view, const Frustum& frustum, bool use_frustum, int* culled);
    void draw_instances(const gl::GpuMesh& mesh, int count, RenderCounters* counters);
};

} // namespace tribbles
