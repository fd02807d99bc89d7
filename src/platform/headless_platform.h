// What the offscreen platforms (OSMesa, EGL) share: no input, no window to
// resize or capture the mouse in, a fixed size, and present() that waits for
// the GL so each frame's cost lands in its own frame time.
#pragma once
#include <chrono>

#include "gfx/gl.h"
#include "platform/platform.h"

namespace tribbles {

class HeadlessPlatform : public Platform {
public:
    bool headless() const override { return true; }
    void poll(InputFrame* input) override { input->begin_frame(); }
    int width() const override { return width_; }
    int height() const override { return height_; }
    void present() override { glFinish(); }
    double seconds() const override {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    void wait_events(double) override {}
    void set_fullscreen(bool) override {}
    bool fullscreen() const override { return false; }
    void set_mouse_captured(bool) override {}
    bool mouse_captured() const override { return false; }

protected:
    int width_ = 0, height_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace tribbles
