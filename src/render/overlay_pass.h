// The overlay, drawn last over the finished frame: status and key help panels
// (render/overlay_layout.h) as one blended, indexed draw of quads in pixel
// coordinates. Cheap by construction: a few thousand quads at most, rebuilt
// on the CPU into reused storage, one buffer orphan, no depth, no texture.
#pragma once
#include <string>
#include <vector>

#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "render/frame_view.h"
#include "render/overlay_layout.h"

namespace tribbles {

struct OverlayPassDesc {
    std::string shader_dir;
};

class OverlayPass {
public:
    static constexpr int kMaxQuads = 8192; // the help panel needs ~2500

    bool init(const OverlayPassDesc& desc, std::string* error);
    // Over the finished frame in `target`'s framebuffer: no depth, blended.
    void draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters);

private:
    gl::Program program_;
    gl::VertexArray vao_;
    gl::Buffer vertices_, indices_;
    std::vector<OverlayVertex> staging_; // reserved once: kMaxQuads * 4
    GLint pixel_to_ndc_ = -1;
};

} // namespace tribbles
