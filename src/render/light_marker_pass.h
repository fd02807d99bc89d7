// Draws the light's marker: a small sun with a soft halo where the light
// "is" (FrameView::light_marker), added onto the frame after the opaque
// passes. It tests depth, so walls and tribbles hide it, and writes none.
#pragma once
#include <string>

#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "render/frame_view.h"

namespace tribbles {

struct LightMarkerPassDesc {
    std::string shader_dir;
    float radius = 1.2f; // metres, halo included
};

class LightMarkerPass {
public:
    bool init(const LightMarkerPassDesc& desc, std::string* error);
    // Into `target`'s framebuffer, after the opaque passes.
    void draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters) const;

private:
    LightMarkerPassDesc desc_;
    gl::Program program_;
    gl::VertexArray empty_; // core profile needs a bound VAO even without attributes
    GLint marker_uniform_ = -1;
};

} // namespace tribbles
