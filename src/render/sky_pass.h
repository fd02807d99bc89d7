// Draws the sky behind everything: a screen-covering triangle at the far
// plane, depth-tested against the opaque passes so it shades only the pixels
// they left empty. Its colours follow the travelling light.
#pragma once
#include <string>

#include "gfx/gl_handles.h"
#include "render/frame_view.h"

namespace tribbles {

struct SkyPass {
    gl::Program program;
    gl::VertexArray empty; // core profile needs a bound VAO even without attributes

    bool init(const std::string& shader_dir, std::string* error);
    void draw(RenderCounters* counters) const;
};

} // namespace tribbles
