// The rims of the fur's outer shadow shells (fur.shadow_rims): each shell
// above the solid coat is drawn into the shadow map as a ring facing the
// light, from the solid coat's edge out past the shell's silhouette
// (shaders/shadow_fur_rim.*), instead of its whole mesh: the shadow pass's
// cost on llvmpipe is its casters' triangles and shaded fragments, and
// inside the solid coat's disc the outer shells change nothing that lies
// outside the coat. Where the ring's light ray meets the shell, the hair is
// tested as a shell's fragment would be and the depth is the shell's there.
#pragma once
#include <string>

#include <glm/mat4x4.hpp>

#include "gfx/gpu_mesh.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"

namespace tribbles {

class FurRimCaster {
public:
    // `instances`: the buffer of fur instance records the draws read.
    bool init(const std::string& shader_dir, GLuint instances, std::string* error);
    explicit operator bool() const { return bool(program_); }
    const gl::Program& program() const { return program_; }
    // The records [0, count) of the bound instance buffer, with the hair
    // texture already bound; solid shells (at or below `solid_height`) are
    // left to the solid program, whose facets lie up to `solid_sag_texels`
    // map texels inside its sphere.
    void draw(const gl::PassState& caster, const glm::mat4& light_view_projection, float solid_height,
              float solid_sag_texels, int count);

private:
    gl::Program program_;
    gl::GpuMesh ring_;
};

} // namespace tribbles
