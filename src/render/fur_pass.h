// Shell fur (Lengyel et al. 2001, after the 2007 seed): every visible tribble
// gets N concentric shells around its opaque core, all of them in ONE
// instanced draw (an instance is one shell of one tribble). Tribbles are
// sorted back to front and shells drawn inner to outer, so alpha blending
// composes correctly; cores and room are drawn first so shell fragments hidden
// behind them die at the depth test. The shell count is chosen per tribble per
// frame from its projected size (fur/fur_lod.h): no texture is rebuilt.
#pragma once
#include <string>
#include <vector>

#include "fur/fur_bend.h"
#include "fur/fur_lod.h"
#include "fur/fur_tunables.h"
#include "fur/shell_mesh_lod.h"
#include "gfx/gpu_mesh.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"
#include "render/fin_pass.h"
#include "render/fur_march.h"
#include "render/fur_rim_caster.h"
#include "render/frame_view.h"
#include "render/fur_target.h"
#include "render/instance_records.h"

namespace tribbles {

struct HairLayout;

// The fur's proportions relative to a tribble's physics radius.
struct FurShape {
    float core_fraction = 0.70f;   // opaque core radius / radius
    float depth_fraction = 0.34f;  // fur depth (root to longest tip) / radius
};

struct FurPassDesc {
    std::string shader_dir;
    FurShape shape;
    FurTunables tunables;         // fur.*: shells, LOD, shadow shells, instancing, tremble
    bool cull = true;             // cull.enabled
    float reference_shells = 32;  // opacity is matched to this many shells (fur/fur_lod.h)
    std::vector<std::string> receiver_defines; // shadow_receiver_defines() for the lit program
};

class FurPass {
public:
    bool init(const FurPassDesc& desc, std::string* error);
    // Main pass into `target`'s framebuffer, after every opaque surface:
    // culls, sorts, picks shell counts, fills the instance list and draws
    // the fins (fur.fins) and then the shells blended over what is there,
    // testing depth without writing it; at fur.scale < 1 into a reduced
    // target composited onto `target` (render/fur_target.h).
    void draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters);
    // Shadow pass with the caster state `target`: shells write depth where
    // their hair coverage exceeds 0.03 (shaders/fur.frag), with at most
    // fur.shadow_shells shells per tribble; with fur.shadow_solid the
    // outermost up to its height writes it everywhere (no hair test), and
    // with fur.shadow_rims the shells above it only beyond it.
    void draw_depth(const FrameView& view, const gl::PassState& target, const glm::mat4& light_view_projection,
                    RenderCounters* counters);

private:
    struct Visible {
        float depth;     // view-space distance, for back-to-front order
        int body;        // index into FrameView::bodies
        float shells;    // real-valued shell count
        int level;       // shell tessellation, index into kShellMeshLevels
    };
    // Consecutive records (tribbles in draw order) of one tessellation.
    struct Run {
        int level, first, count;
    };
    struct ShellMesh {
        gl::GpuMesh mesh;
        int face_vertices = 0;
    };
    // Instance records of one pass, reused frame to frame: a shell each, or
    // with fur.march a tribble each (bend_height.w its shell count).
    struct InstanceList {
        std::vector<FurInstanceRecord> data;
        std::vector<Run> runs;
        int count = 0;  // records
        int shells = 0; // shells they stand for
    };
    // shadow: cull against the light's frustum (light_vp, a map `shadow_width`
    // texels wide) and cap the shell count.
    // main pass: `pixel_scale` is the shells' target's pixels per frame pixel;
    // `per_tribble`: one record a tribble, for the march.
    void fill_instances(const FrameView& view, const glm::mat4* light_vp, int shadow_width, float pixel_scale,
                        bool per_tribble, InstanceList* out);
    void draw_instances(const gl::Program& program, const InstanceList& list, RenderCounters* counters);
    // The main pass's coat with fur.march, with the state the shells would
    // draw with (into the frame, or the reduced target).
    void draw_march(const gl::PassState& shells, bool reduced, float beat, RenderCounters* counters);
    // The pixels of `target`'s viewport the visible tribbles (fill_instances)
    // may cover, as disjoint rectangles.
    const std::vector<PixelRect>& screen_rects(const FrameView& view, const gl::PassState& target);
    // The hair texture's mip bias for a target at `scale` of the frame
    // (fur.scale_sharpen), in every lit program.
    void set_hair_lod_bias(float scale);
    // Hair hue, rim strength and the coat's optical depth (fur.* look knobs).
    void set_constant_uniforms(const HairLayout& layout);
    void set_shading_uniforms(const gl::Program& program, const HairLayout& layout);

    FurPassDesc desc_;
    FurLodParams lod_;   // from desc_.tunables
    FurBendParams bend_; // from desc_.tunables
    gl::Program program_, depth_program_;
    gl::Program depth_solid_program_; // with fur.shadow_solid: the solid coat's shell, no hair test
    FurRimCaster rim_;                // with fur.shadow_rims: the outer shadow shells' rims
    FinPass fins_; // with fur.fins, drawn just before the shells
    FurMarch march_; // with fur.march, drawn instead of the shells and fins
    ShellMesh shells_[kShellMeshLevelCount]; // finest first
    gl::Buffer instances_;
    gl::Texture hair_;
    FurTarget reduced_; // with fur.scale < 1
    ScreenTiles tiles_;              // where reduced_ works, reused frame to frame
    std::vector<PixelRect> rects_;
    float hair_lod_bias_ = 0; // set in the lit programs (a uniform starts at 0)
    GLint face_vertices_uniform_[2] = {-1, -1}; // u_face_vertices in program_, depth_program_ (the solid reads no hair)
    std::vector<Visible> visible_;
    InstanceList main_, shadow_;
};

} // namespace tribbles
