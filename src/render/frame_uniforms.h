// The per-frame values every program reads (camera, light, clock), uploaded
// once per frame into one uniform buffer bound at kFrameBinding. Its layout
// matches `uniform Frame` in shaders/frame.glsl (std140).
#pragma once
#include "gfx/gl_handles.h"
#include "render/frame_view.h"

namespace tribbles {

constexpr GLuint kFrameBinding = 0;

class FrameUniforms {
public:
    void init();
    void upload(const FrameView& view);
    // Connects a program's `Frame` block to the buffer's binding point, and
    // its `Shadow` block and shadow sampler when it has them (shadow_receiver.h).
    static void attach(const gl::Program& program);

private:
    gl::Buffer buffer_;
};

} // namespace tribbles
