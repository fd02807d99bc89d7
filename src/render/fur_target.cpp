#include "render/fur_target.h"

#include <algorithm>

#include "gfx/gl_debug.h"
#include "render/frame_uniforms.h"
#include "render/scaled_target.h"

namespace tribbles {
namespace {

constexpr GLuint kSceneDepthUnit = 0, kFurUnit = 1, kFurDepthUnit = 2;

gl::Texture make_texture_2d(GLenum internal, GLenum format, GLenum type, int width, int height, const char* label) {
    gl::Texture t = gl::make_texture(GL_TEXTURE_2D, label);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), width, height, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

void bind_texture(GLuint unit, const gl::Texture& t) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, t.get());
}

void draw_viewport_triangle(const gl::Program& program, const gl::VertexArray& empty) {
    glUseProgram(program.get());
    glBindVertexArray(empty.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

} // namespace

float fur_target_scale(int height, float scale, int min_height) {
    if (!(scale < 1) || height <= min_height) return 1.0f;
    return std::max(scale, float(min_height) / float(height));
}

bool FurTarget::init(const std::string& shader_dir, std::string* error) {
    reduce_ = gl::build_program({shader_dir, "fur_target", {"FUR_REDUCE 1"}}, error);
    if (!reduce_) return false;
    composite_ = gl::build_program({shader_dir, "fur_target", {}}, error);
    if (!composite_) return false;
    FrameUniforms::attach(composite_);
    for (const gl::Program* p : {&reduce_, &composite_}) {
        glUseProgram(p->get());
        glUniform1i(gl::uniform(*p, "u_scene_depth"), kSceneDepthUnit);
    }
    glUniform1i(gl::uniform(composite_, "u_fur"), kFurUnit);
    glUniform1i(gl::uniform(composite_, "u_fur_depth"), kFurDepthUnit);
    glUseProgram(0);
    empty_ = gl::make_vertex_array("fur target (no attributes)");
    glBindVertexArray(0);
    return true;
}

void FurTarget::make_scene_depth(int width, int height) {
    if (scene_depth_fbo_ && width == scene_width_ && height == scene_height_) return;
    scene_width_ = width;
    scene_height_ = height;
    // Depth with stencil as the scene's (a depth copy needs the same format).
    scene_depth_ = make_texture_2d(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, width, height,
                                   "fur target: scene depth");
    scene_depth_fbo_ = gl::make_framebuffer("fur target: scene depth");
    glBindFramebuffer(GL_FRAMEBUFFER, scene_depth_fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, scene_depth_.get(), 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
}

void FurTarget::make_storage(int width, int height) {
    if (fbo_ && width == width_ && height == height_) return;
    width_ = width;
    height_ = height;
    color_ = make_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height, "fur target colour");
    depth_ = make_texture_2d(GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, width, height,
                             "fur target depth");
    fbo_ = gl::make_framebuffer("fur target");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth_.get(), 0);
    color_fbo_ = gl::make_framebuffer("fur target colour only");
    glBindFramebuffer(GL_FRAMEBUFFER, color_fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
}

bool FurTarget::copy_scene_depth(const gl::PassState& scene) {
    if (copy_failed_) return false;
    const int w = scene.viewport[2], h = scene.viewport[3];
    make_scene_depth(w, h);
    // Errors from earlier passes are counted (not swallowed), so the one
    // checked below is the blit's own.
    gl::drain_errors("the passes before the fur's reduced target");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, scene_depth_fbo_.get());
    glDisable(GL_SCISSOR_TEST);
    glBlitFramebuffer(scene.viewport[0], scene.viewport[1], scene.viewport[0] + w, scene.viewport[1] + h, 0, 0, w, h,
                      GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    // Back to the scene: whatever draws next (the overlay, a panel) draws there.
    glBindFramebuffer(GL_FRAMEBUFFER, scene.framebuffer);
    if (glGetError() != GL_NO_ERROR) {
        copy_failed_ = true;
        return false;
    }
    return true;
}

bool FurTarget::begin(const gl::PassState& scene, float scale, gl::PassState* shells) {
    if (!copy_scene_depth(scene)) return false;
    const int w = scene.viewport[2], h = scene.viewport[3];
    int lw = 0, lh = 0;
    scaled_size(w, h, scale, &lw, &lh);
    make_storage(lw, lh);
    // The nearest scene depth under each pixel, and a transparent colour.
    gl::PassState reduce = gl::target_state(fbo_.get(), lw, lh);
    reduce.depth_test = gl::DepthTest::Off; // still writes depth (GL: depth writes need the test enabled)
    gl::apply(reduce);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    bind_texture(kSceneDepthUnit, scene_depth_);
    glUseProgram(reduce_.get());
    glUniform2f(gl::uniform(reduce_, "u_ratio"), float(w) / float(lw), float(h) / float(lh));
    draw_viewport_triangle(reduce_, empty_);

    *shells = scene;
    shells->framebuffer = fbo_.get();
    shells->viewport[0] = shells->viewport[1] = 0;
    shells->viewport[2] = lw;
    shells->viewport[3] = lh;
    shells->stencil_mark = -1; // the composite marks the scene's stencil
    shells->blend = gl::Blend::OverCoverage;
    return true;
}

gl::PassState FurTarget::color_only(const gl::PassState& shells) const {
    gl::PassState s = shells;
    s.framebuffer = color_fbo_.get();
    s.depth_test = gl::DepthTest::Off;
    s.depth_write = false;
    return s;
}

void FurTarget::composite(const gl::PassState& scene) {
    gl::PassState s = scene;
    s.depth_test = gl::DepthTest::Off;
    s.depth_write = false;
    s.cull = gl::Cull::Off;
    s.blend = gl::Blend::Premultiplied;
    gl::apply(s);
    bind_texture(kSceneDepthUnit, scene_depth_);
    bind_texture(kFurUnit, color_);
    bind_texture(kFurDepthUnit, depth_);
    glUseProgram(composite_.get());
    glUniform2f(gl::uniform(composite_, "u_ratio"), float(scene.viewport[2]) / float(width_),
                float(scene.viewport[3]) / float(height_));
    draw_viewport_triangle(composite_, empty_);
    for (GLuint unit : {kFurDepthUnit, kFurUnit, kSceneDepthUnit}) bind_texture(unit, gl::Texture());
}

} // namespace tribbles
