#include "render/light_marker_pass.h"

#include "gfx/shader.h"
#include "render/frame_uniforms.h"

namespace tribbles {

bool LightMarkerPass::init(const std::string& shader_dir, std::string* error) {
    program = gl::build_program({shader_dir, "light_marker", {}}, error);
    if (!program) return false;
    FrameUniforms::attach(program);
    marker_uniform = gl::uniform(program, "u_marker");
    empty = gl::make_vertex_array("light marker (no attributes)");
    glBindVertexArray(0);
    return true;
}

void LightMarkerPass::draw(const FrameView& view, RenderCounters* counters) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE); // light adds up
    glUseProgram(program.get());
    glUniform4f(marker_uniform, view.light_marker.x, view.light_marker.y, view.light_marker.z, radius);
    glBindVertexArray(empty.get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
}

} // namespace tribbles
