// Draws the sky behind everything: a screen-covering triangle at the far
// plane, depth-tested against the opaque passes so it shades only the pixels
// they left empty. Its colours follow the travelling light.
#pragma once
#include <string>

#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "render/frame_view.h"

namespace tribbles {

struct SkyPassDesc {
    std::string shader_dir;
};

class SkyPass {
public:
    bool init(const SkyPassDesc& desc, std::string* error);
    // Into `target`'s framebuffer, after the opaque passes.
    void draw(const gl::PassState& target, RenderCounters* counters) const;

private:
    gl::Program program_;
    gl::VertexArray empty_; // core profile needs a bound VAO even without attributes
};

} // namespace tribbles
