#include "render/sky_pass.h"

#include "gfx/shader.h"
#include "render/frame_uniforms.h"

namespace tribbles {

bool SkyPass::init(const std::string& shader_dir, std::string* error) {
    program = gl::build_program({shader_dir, "sky", {}}, error);
    if (!program) return false;
    FrameUniforms::attach(program);
    empty = gl::make_vertex_array("sky (no attributes)");
    glBindVertexArray(0);
    return true;
}

void SkyPass::draw(RenderCounters* counters) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL); // the cleared depth is 1, the sky's too
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glUseProgram(program.get());
    glBindVertexArray(empty.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
}

} // namespace tribbles
