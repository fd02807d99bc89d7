// The overlay, drawn last over the finished frame: status and key help panels
// (render/overlay_layout.h) as one blended, indexed draw of quads in pixel
// coordinates. Cheap by construction: a few thousand quads at most, rebuilt
// on the CPU into reused storage, one buffer orphan, no depth, no texture.
#pragma once
#include <string>
#include <vector>

#include "gfx/gl_handles.h"
#include "render/frame_view.h"
#include "render/overlay_layout.h"

namespace tribbles {

struct OverlayPass {
    static constexpr int kMaxQuads = 8192; // the help panel needs ~2500

    gl::Program program;
    gl::VertexArray vao;
    gl::Buffer vertices, indices;
    std::vector<OverlayVertex> staging; // reserved once: kMaxQuads * 4
    GLint pixel_to_ndc = -1;

    bool init(const std::string& shader_dir, std::string* error);
    void draw(const FrameView& view, RenderCounters* counters);
};

} // namespace tribbles
