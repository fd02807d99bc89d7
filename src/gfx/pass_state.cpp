#include "gfx/pass_state.h"

namespace tribbles::gl {

PassState target_state(GLuint fbo, int width, int height) {
    PassState s;
    s.framebuffer = fbo;
    s.viewport[2] = width;
    s.viewport[3] = height;
    return s;
}

static void set_enabled(GLenum cap, bool on) {
    if (on) glEnable(cap);
    else glDisable(cap);
}

static void apply_blend(Blend blend) {
    set_enabled(GL_BLEND, blend != Blend::Off);
    switch (blend) {
    case Blend::Off: break;
    case Blend::Over: glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE); break;
    case Blend::OverAlpha: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); break;
    case Blend::Add: glBlendFunc(GL_ONE, GL_ONE); break;
    case Blend::OverCoverage: glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA); break;
    case Blend::Premultiplied: glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE); break;
    }
}

void apply(const PassState& s) {
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glViewport(s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]);
    glDisable(GL_SCISSOR_TEST);
    set_enabled(GL_DEPTH_TEST, s.depth_test != DepthTest::Off);
    if (s.depth_test != DepthTest::Off) glDepthFunc(s.depth_test == DepthTest::Less ? GL_LESS : GL_LEQUAL);
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    apply_blend(s.blend);
    set_enabled(GL_CULL_FACE, s.cull != Cull::Off);
    if (s.cull == Cull::Back) glCullFace(GL_BACK);
    const GLboolean c = s.color_write ? GL_TRUE : GL_FALSE;
    glColorMask(c, c, c, c);
    set_enabled(GL_POLYGON_OFFSET_FILL, s.depth_offset);
    if (s.depth_offset) glPolygonOffset(s.offset_factor, s.offset_units);
    set_enabled(GL_STENCIL_TEST, s.stencil_mark >= 0 || s.stencil_skip >= 0);
    glStencilMask(s.stencil_mark < 0 && s.stencil_skip >= 0 ? 0 : 0xFF); // glClear honours it too
    if (s.stencil_mark >= 0) {
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glStencilFunc(GL_ALWAYS, s.stencil_mark, 0xFF);
    } else if (s.stencil_skip >= 0) {
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(GL_NOTEQUAL, s.stencil_skip, 0xFF);
    }
}

} // namespace tribbles::gl
