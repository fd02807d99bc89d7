#include "render/light_marker_pass.h"

#include "gfx/shader.h"
#include "render/frame_uniforms.h"

namespace tribbles {

bool LightMarkerPass::init(const LightMarkerPassDesc& desc, std::string* error) {
    desc_ = desc;
    program_ = gl::build_program({desc.shader_dir, "light_marker", {}}, error);
    if (!program_) return false;
    FrameUniforms::attach(program_);
    marker_uniform_ = gl::uniform(program_, "u_marker");
    empty_ = gl::make_vertex_array("light marker (no attributes)");
    glBindVertexArray(0);
    return true;
}

void LightMarkerPass::draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters) const {
    gl::PassState s = target;
    s.depth_write = false;
    s.cull = gl::Cull::Off;
    s.blend = gl::Blend::Add; // light adds up
    gl::apply(s);
    glUseProgram(program_.get());
    glUniform4f(marker_uniform_, view.light_marker.x, view.light_marker.y, view.light_marker.z, desc_.radius);
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    counters->draw_calls += 1;
    glBindVertexArray(0);
}

} // namespace tribbles
