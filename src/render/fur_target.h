// The fur shells at a fraction of the frame's resolution (fur.scale). llvmpipe
// pays per shell fragment and per touched 4x4 block, so at half resolution the
// shells cost about a quarter; the shell and mesh LOD see the larger pixels too.
//   begin():     copies the scene's depth, reduces it to the target's size
//                (the NEAREST surface under each low-resolution pixel, so a
//                core hides the fur behind it there) and clears the colour.
//   (the shells draw "over" into it: premultiplied colour and coverage)
//   composite(): blends it onto the frame, colour + (1 - coverage) * frame,
//                upsampled bilinearly but depth-aware: a low-resolution
//                texel counts at a full-resolution pixel only where the
//                surface it was tested against is not behind that pixel's,
//                so a core's edge stays crisp in front of fur behind it.
#pragma once
#include <string>

#include "gfx/gl_handles.h"
#include "gfx/pass_state.h"
#include "gfx/shader.h"

namespace tribbles {

// The share of a frame `height` pixels tall the shells draw at: `scale`, but
// never below `min_height` pixels (nor above the frame).
float fur_target_scale(int height, float scale, int min_height);

class FurTarget {
public:
    bool init(const std::string& shader_dir, std::string* error);
    // Starts drawing at `scale` of `scene`'s viewport: false (nothing done)
    // where the scene's depth cannot be copied (another depth format, e.g. a
    // window's own framebuffer); draw at full resolution then.
    // `shells` is the state to draw the shells with.
    bool begin(const gl::PassState& scene, float scale, gl::PassState* shells);
    // Blends the shells onto `scene` (its stencil marks with them).
    void composite(const gl::PassState& scene);
    int width() const { return width_; }
    int height() const { return height_; }

    // For the ray-marched coat (render/fur_march.h), which tests its samples
    // against a depth texture instead of the depth buffer:
    // copies `scene`'s depth into scene_depth() (what begin() does first);
    // false where it cannot (as begin()).
    bool copy_scene_depth(const gl::PassState& scene);
    GLuint scene_depth() const { return scene_depth_.get(); }
    // After begin(): the reduced target's nearest scene depth, and the state
    // to draw into its colour alone (no depth attached, so that depth can be
    // read while drawing).
    GLuint reduced_depth() const { return depth_.get(); }
    gl::PassState color_only(const gl::PassState& shells) const;

private:
    void make_scene_depth(int width, int height);
    void make_storage(int width, int height);

    gl::Program reduce_, composite_;
    gl::VertexArray empty_;
    gl::Framebuffer scene_depth_fbo_, fbo_, color_fbo_;
    gl::Texture scene_depth_, color_, depth_;
    int scene_width_ = 0, scene_height_ = 0, width_ = 0, height_ = 0;
    bool copy_failed_ = false;
};

} // namespace tribbles
