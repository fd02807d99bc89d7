// Draws the tribbles' opaque bodies: instanced cube-spheres, one draw per
// tessellation (finer for bodies larger on screen), skipping those outside
// the view frustum; and the same
// depth-only from the light into the shadow map, skipping those outside the
// light's frustum.
#pragma once
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gfx/gpu_mesh.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"
#include "render/frame_view.h"
#include "render/instance_records.h"

namespace tribbles {

struct Frustum;

// Quads per cube edge of the body spheres, finest first: 16 keeps close
// silhouettes round (3072 triangles per body). A smaller core on screen gets
// the coarsest whose flat triangles sag less than kCoreMeshErrorPx inside the
// sphere (fur/shell_mesh_lod.h's cube_sphere_sag): a far core's cost on
// llvmpipe is its vertices and triangle setup, not its few pixels, and fur
// covers it.
constexpr int kCoreMeshLevels[] = {16, 8, 4};
constexpr int kCoreMeshLevelCount = int(sizeof(kCoreMeshLevels) / sizeof(kCoreMeshLevels[0]));
constexpr float kCoreMeshErrorPx = 0.5f;

// The level (index into kCoreMeshLevels) for a core of `radius_px` pixels.
int core_mesh_level(float radius_px);

struct BodyPassDesc {
    std::string shader_dir;
    bool cull = true;                          // cull.enabled
    float radius_scale = 1.0f;                 // drawn radius / physics radius (the fur's core)
    std::vector<std::string> receiver_defines; // shadow_receiver_defines() for the lit program
    bool under_coat = false; // render.core_coat where the fur's coat shadows every core (render/core_coat.h): no direct light, no shadow depth
};

class BodyPass {
public:

    bool init(const BodyPassDesc& desc, std::string* error);
    // Main pass into `target` (Renderer: the frame's framebuffer, depth
    // tested and written, back faces culled), which it draws with as it is.
    void draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters);
    // Into the shadow map with the caster state `target` (ShadowPass::caster_state):
    // depth only, from the light. Returns how many bodies cast (under the
    // coat they cast through it and are not drawn); *culled gets how many it
    // skipped.
    int draw_depth(const FrameView& view, const gl::PassState& target, const glm::mat4& light_view_projection,
                   RenderCounters* counters, int* culled);

private:
    // Fills `staging_` with the bodies inside `frustum` (all when !use_frustum).
    int gather(const FrameView& view, const Frustum& frustum, bool use_frustum, int* culled);
    // Orders `staging_` finest mesh first; counts[l]: bodies at level l.
    void sort_by_mesh_level(const FrameView& view, int* counts);
    void upload_instances(); // staging_ into instances_ (left bound to GL_ARRAY_BUFFER)
    void draw_run(const gl::GpuMesh& mesh, int first, int count, RenderCounters* counters);

    BodyPassDesc desc_;
    gl::Program program_, depth_program_;
    GLint depth_matrix_ = -1;             // u_caster_view_projection in depth_program_
    gl::GpuMesh spheres_[kCoreMeshLevelCount];    // kCoreMeshLevels, finest first
    gl::GpuMesh shadow_sphere_;           // coarse, for the shadow map
    gl::Buffer instances_;                // per-instance records, refilled each frame
    std::vector<BodyInstanceRecord> staging_, sorted_; // reused host copies (no per-frame allocation)
    std::vector<int> levels_;                           // reused: each staged body's mesh level
};

} // namespace tribbles
