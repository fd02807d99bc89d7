// The scene at a fraction of the window's size: an offscreen colour and
// depth target that the scene passes draw into (it stands in for the screen's
// framebuffer while they run), then upsampled to the screen with a linear
// filter, so the overlay and the panel drawn after stay at full resolution.
#pragma once
#include "gfx/gl_handles.h"

namespace tribbles {

// The scene's size at `scale` of a width x height window: each side rounded,
// at least 1 pixel, never larger than the window.
// The scale a frame `height` pixels tall draws at for a `scale` that may
// not make it shorter than min_height (or than itself): 1 at or below
// min_height, otherwise at least min_height / height. The scene's render
// scale and the fur's reduced target both follow it.
float scene_scale(int height, float scale, int min_height);
void scaled_size(int width, int height, float scale, int* scaled_width, int* scaled_height);

class ScaledTarget {
public:
    // Makes (or keeps) storage of width x height and makes it the screen's
    // framebuffer (gl::set_screen_framebuffer) until resolve().
    void begin(int width, int height);
    // Back to the real screen framebuffer, upsampled onto its width x height.
    void resolve(int screen_width, int screen_height);
    bool active() const { return screen_ != kNone; }

private:
    static constexpr GLuint kNone = ~GLuint(0);
    gl::Framebuffer fbo_;
    gl::Texture color_, depth_;
    int width_ = 0, height_ = 0;
    GLuint screen_ = kNone; // the screen's framebuffer while the scene draws here
};

} // namespace tribbles
