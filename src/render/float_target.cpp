#include "render/float_target.h"

namespace tribbles {
namespace {

gl::Texture make_attachment(GLenum internal, GLenum format, GLenum type, int width, int height, const char* label) {
    gl::Texture t = gl::make_texture(GL_TEXTURE_2D, label);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), width, height, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

} // namespace

GLuint FloatColorTarget::framebuffer(int width, int height) {
    if (fbo_ && width == width_ && height == height_) return fbo_.get();
    width_ = width;
    height_ = height;
    color_ = make_attachment(GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height, "float colour");
    depth_stencil_ = make_attachment(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, width, height,
                                     "float target depth");
    if (!fbo_) fbo_ = gl::make_framebuffer("float colour target");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth_stencil_.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) fbo_.reset();
    return fbo_.get();
}

void FloatColorTarget::resolve(GLuint screen) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, screen);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, screen);
}

void FloatColorTarget::bind_for_reading() const {
    if (fbo_) glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
}

} // namespace tribbles
