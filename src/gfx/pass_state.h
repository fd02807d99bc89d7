// The GL state a pass draws with, as a value: which framebuffer and viewport,
// how depth is tested and written, how colour blends, which faces are culled,
// whether colour is written, whether depth is offset and whether fragments
// mark the stencil. Every pass applies
// its own at the start, so none depends on what the one before it left.
#pragma once
#include "gfx/gl.h"

namespace tribbles::gl {

enum class DepthTest { Off, Less, LessEqual };
enum class Blend {
    Off,
    Over,       // colour over what is there (source alpha); destination alpha kept
    OverAlpha,  // the same, alpha blended too
    Add,        // colour and alpha add up
    OverCoverage,  // over, into a transparent target: premultiplied colour, alpha = coverage
    Premultiplied, // premultiplied colour over what is there; destination alpha kept
};
enum class Cull { Off, Back };

struct PassState {
    GLuint framebuffer = 0;
    GLint viewport[4] = {0, 0, 0, 0}; // x, y, width, height
    DepthTest depth_test = DepthTest::Less;
    bool depth_write = true;
    Blend blend = Blend::Off;
    Cull cull = Cull::Back;
    bool color_write = true;
    bool depth_offset = false;         // glPolygonOffset(offset_factor, offset_units) on filled faces
    float offset_factor = 0, offset_units = 0;
    // >= 0: every fragment that passes the depth test writes this value into
    // the stencil (the benchmark's coverage marks, render/coverage_pass.h);
    // -1: the stencil test is off.
    int stencil_mark = -1;
    // >= 0 (with stencil_mark -1): fragments where the stencil holds this
    // value are not drawn (tested before the shader runs).
    int stencil_skip = -1;
};

// The state to draw into framebuffer `fbo` of width x height with: depth
// tested (less) and written, no blending, back faces culled.
PassState target_state(GLuint fbo, int width, int height);

// Sets every piece of state above (and turns the scissor test off).
void apply(const PassState& state);

} // namespace tribbles::gl
