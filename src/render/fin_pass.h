// Fins at the fur's silhouettes (fur/fin_mesh.h): drawn by the fur pass
// just before the shells (whose hair lies over a fin's root), in the same
// back-to-front tribble order, with the same blending and depth test, and
// shaded by the same fragment shader
// (shaders/fur.frag with FUR_FIN). One instanced draw: an instance is one
// tribble, the instance record its innermost shell's.
#pragma once
#include <string>
#include <vector>

#include "gfx/gpu_mesh.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"
#include "render/frame_view.h"
#include "render/instance_records.h"

namespace tribbles {

struct HairLayout;

struct FinPassDesc {
    std::string shader_dir;
    std::vector<std::string> defines; // the shells' lit program's
    const HairLayout* layout = nullptr; // the shells' hair, seen from the side
    float strength = 1;                 // fur.fins
};

class FinPass {
public:
    bool init(const FinPassDesc& desc, std::string* error);
    explicit operator bool() const { return bool(program_); }
    // The fin program, for the fur pass to set the uniforms it shares with
    // the shells (fur shape, bend, shading).
    const gl::Program& program() const { return program_; }
    // `shells`: the fur pass's instance records, tribble by tribble in draw
    // order; the fins use the first record of each tribble. `hair_layout`:
    // the shells' texture, which the marched self-shadow reads.
    void draw(const std::vector<FurInstanceRecord>& shells, const gl::PassState& shell_state, GLuint hair_layout,
              RenderCounters* counters);

private:
    gl::Program program_;
    gl::GpuMesh mesh_;
    gl::Buffer instances_;
    gl::Texture side_view_;
    std::vector<FurInstanceRecord> tribbles_; // reused frame to frame
};

} // namespace tribbles
