// Draws the light's marker: a small sun with a soft halo where the light
// "is" (FrameView::light_marker), added onto the frame after the opaque
// passes. It tests depth, so walls and tribbles hide it, and writes none.
#pragma once
#include <string>

#include "gfx/gl_handles.h"
#include "render/frame_view.h"

namespace tribbles {

struct LightMarkerPass {
    gl::Program program;
    gl::VertexArray empty; // core profile needs a bound VAO even without attributes
    GLint marker_uniform = -1;
    float radius = 1.2f;   // metres, halo included

    bool init(const std::string& shader_dir, std::string* error);
    void draw(const FrameView& view, RenderCounters* counters) const;
};

} // namespace tribbles
