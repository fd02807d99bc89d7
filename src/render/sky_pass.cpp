#include "render/sky_pass.h"

#include "gfx/shader.h"
#include "render/frame_uniforms.h"

namespace tribbles {

bool SkyPass::init(const SkyPassDesc& desc, std::string* error) {
    program_ = gl::build_program({desc.shader_dir, "sky", {}}, error);
    if (!program_) return false;
    FrameUniforms::attach(program_);
    empty_ = gl::make_vertex_array("sky (no attributes)");
    glBindVertexArray(0);
    return true;
}

void SkyPass::draw(const gl::PassState& target, RenderCounters* counters) const {
    gl::PassState s = target;
    s.depth_test = gl::DepthTest::LessEqual; // the cleared depth is 1, the sky's too
    s.depth_write = false;
    s.cull = gl::Cull::Off;
    gl::apply(s);
    glUseProgram(program_.get());
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    counters->draw_calls += 1;
    glBindVertexArray(0);
}

} // namespace tribbles
