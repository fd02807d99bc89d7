// The frame composed in 32-bit float colour and copied to the screen at the
// end (render.float_color). An 8-bit target rounds the result of every blend
// to 1/255: a shell whose share of a pixel is below half a step changes
// nothing, so 128 faint shells lose light that 32 stronger ones keep, and the
// image depends on the shell count (docs/bench.md, "Error where the eye
// looks"). In float every shell adds its share exactly; only the final copy
// rounds, once.
#pragma once
#include "gfx/gl_handles.h"

namespace tribbles {

class FloatColorTarget {
public:
    // The framebuffer to draw this frame into, made (or remade) at this size:
    // RGBA32F colour, 24-bit depth and 8-bit stencil as the screen's; 0 where
    // the driver cannot (the frame then draws into the screen's 8 bits).
    GLuint framebuffer(int width, int height);
    // Copies the colour to framebuffer `screen` (same size), rounding once;
    // leaves `screen` bound.
    void resolve(GLuint screen) const;
    // Binds this target for glReadPixels (the coverage marks in its stencil);
    // nothing when it could not be made.
    void bind_for_reading() const;

private:
    gl::Framebuffer fbo_;
    gl::Texture color_, depth_stencil_;
    int width_ = 0, height_ = 0;
};

} // namespace tribbles
