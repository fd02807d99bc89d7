#include "render/scaled_target.h"

#include <algorithm>
#include <cmath>

namespace tribbles {

float scene_scale(int height, float scale, int min_height) {
    if (!(scale < 1) || height <= min_height) return 1.0f;
    return std::max(scale, float(min_height) / float(height));
}

void scaled_size(int width, int height, float scale, int* scaled_width, int* scaled_height) {
    const float s = std::isfinite(scale) ? std::clamp(scale, 0.0f, 1.0f) : 1.0f;
    *scaled_width = std::clamp(int(std::lround(float(width) * s)), 1, std::max(width, 1));
    *scaled_height = std::clamp(int(std::lround(float(height) * s)), 1, std::max(height, 1));
}

void ScaledTarget::begin(int width, int height) {
    if (!fbo_ || width != width_ || height != height_) {
        fbo_ = gl::make_framebuffer("scaled scene");
        color_ = gl::make_texture(GL_TEXTURE_2D, "scaled scene colour");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        depth_ = gl::make_texture(GL_TEXTURE_2D, "scaled scene depth");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, width, height, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
                     nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth_.get(), 0);
        width_ = width;
        height_ = height;
    }
    screen_ = gl::screen_framebuffer();
    gl::set_screen_framebuffer(fbo_.get());
}

void ScaledTarget::resolve(int screen_width, int screen_height) {
    if (!active()) return;
    gl::set_screen_framebuffer(screen_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, screen_);
    glDisable(GL_SCISSOR_TEST); // a blit obeys both
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, screen_width, screen_height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, screen_);
    screen_ = kNone;
}

} // namespace tribbles
