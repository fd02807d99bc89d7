#include "render/fur_target.h"

#include <algorithm>
#include <cmath>

#include "gfx/gl_debug.h"
#include "render/frame_uniforms.h"
#include "render/scaled_target.h"

namespace tribbles {
namespace {

constexpr GLuint kSceneDepthUnit = 0, kFurUnit = 1, kFurNearUnit = 2;
// Low-resolution texels each side of a composited rectangle that the
// bilinear taps reach (one) and a margin for rounding.
constexpr int kReduceMargin = 2;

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

void bind_texture(GLuint unit, GLuint t) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, t);
}

// What is attached at `attachment` of the bound framebuffer: its type
// (GL_TEXTURE, GL_RENDERBUFFER, GL_NONE...) and name.
void attachment_of(GLenum attachment, GLint* type, GLint* name) {
    *type = GL_NONE;
    *name = 0;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, type);
    if (*type == GL_TEXTURE || *type == GL_RENDERBUFFER)
        glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, name);
}

void push_rect(float x0, float y0, float x1, float y1, std::vector<float>* v) {
    for (float c : {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1}) v->push_back(c);
}

} // namespace

bool FurTarget::init(const std::string& shader_dir, std::string* error) {
    reduce_ = gl::build_program({shader_dir, "fur_target", {"FUR_REDUCE 1"}}, error);
    if (!reduce_) return false;
    reduce_depth_ = gl::build_program({shader_dir, "fur_target", {"FUR_REDUCE 1", "FUR_REDUCE_DEPTH 1"}}, error);
    if (!reduce_depth_) return false;
    composite_ = gl::build_program({shader_dir, "fur_target", {}}, error);
    if (!composite_) return false;
    composite_packed_ = gl::build_program({shader_dir, "fur_target", {"FUR_PACKED_DEPTH 1"}}, error);
    if (!composite_packed_) return false;
    for (const gl::Program* p : {&reduce_, &reduce_depth_, &composite_, &composite_packed_}) {
        FrameUniforms::attach(*p);
        glUseProgram(p->get());
        glUniform1i(gl::uniform(*p, "u_scene_depth"), kSceneDepthUnit);
        glUniform1i(gl::uniform(*p, "u_fur"), kFurUnit);
        glUniform1i(gl::uniform(*p, "u_fur_near"), kFurNearUnit);
    }
    glUseProgram(0);
    quads_ = gl::make_vertex_array("fur target rectangles");
    quad_vertices_ = gl::make_buffer(GL_ARRAY_BUFFER, "fur target rectangles");
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    // The scene's own depth texture may carry any filter (mipmapped: then
    // incomplete for texelFetch); this sampler reads its level 0 as it is.
    GLuint sampler = 0;
    glGenSamplers(1, &sampler);
    depth_sampler_ = gl::Handle<delete_sampler>(sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_NONE);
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
    near_ = make_texture_2d(GL_RG32F, GL_RG, GL_FLOAT, width, height, "fur target nearest depth");
    const auto attach = [](gl::Framebuffer* fbo, const char* label, GLuint color, GLuint depth) {
        *fbo = gl::make_framebuffer(label);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo->get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
        if (depth) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    };
    attach(&fbo_, "fur target", color_.get(), depth_.get());
    attach(&color_fbo_, "fur target colour only", color_.get(), 0);
    attach(&near_fbo_, "fur target: nearest depth", near_.get(), 0);
    attach(&near_depth_fbo_, "fur target: nearest depth, and for the shells' test", near_.get(), depth_.get());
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

bool FurTarget::alias_scene_color(GLuint scene_framebuffer) {
    glBindFramebuffer(GL_FRAMEBUFFER, scene_framebuffer);
    GLint type = GL_NONE, name = 0;
    attachment_of(GL_COLOR_ATTACHMENT0, &type, &name);
    if (type != GL_TEXTURE && type != GL_RENDERBUFFER) return false;
    if (!scene_color_fbo_) scene_color_fbo_ = gl::make_framebuffer("fur target: the scene's colour alone");
    // Attached again every frame: a name may come back for a new texture.
    glBindFramebuffer(GL_FRAMEBUFFER, scene_color_fbo_.get());
    if (type == GL_TEXTURE) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, GLuint(name), 0);
    else glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, GLuint(name));
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

void FurTarget::read_depth_back(const glm::mat4* projection) {
    read_back_ = projection != nullptr;
    if (projection) projection22_ = (*projection)[2][2], projection32_ = (*projection)[3][2];
}

bool FurTarget::read_back(const gl::PassState& scene) {
    if (read_back_failed_) return false;
    const int w = scene.viewport[2], h = scene.viewport[3];
    packed_.resize(std::size_t(w) * std::size_t(h));
    gl::drain_errors("the passes before the fur's reduced target");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, scene.framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(scene.viewport[0], scene.viewport[1], w, h, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, packed_.data());
    if (glGetError() != GL_NO_ERROR) {
        read_back_failed_ = true;
        return false;
    }
    // The composite reads it as it is (shaders/fur_target.frag,
    // FUR_PACKED_DEPTH), uploaded where it draws (upload_packed()).
    if (!packed_depth_ || w != packed_width_ || h != packed_height_) {
        packed_depth_ = make_texture_2d(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, w, h, "fur target: scene depth read back");
        packed_width_ = w;
        packed_height_ = h;
    }
    return true;
}

void FurTarget::upload_packed(const std::vector<PixelRect>& where) {
    glBindTexture(GL_TEXTURE_2D, packed_depth_.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, packed_width_);
    for (const PixelRect& r : where) {
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y0);
        glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                        packed_.data());
    }
    for (GLenum p : {GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS}) glPixelStorei(p, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

bool FurTarget::find_source(const gl::PassState& scene, bool depth_test, Source* source) {
    // The scene's own depth texture, read while the composite draws into a
    // framebuffer of its colour alone (no copy, no feedback loop); where
    // the stencil marks, the composite needs the scene's own framebuffer.
    if (scene.framebuffer != 0 && scene.stencil_mark < 0) {
        glBindFramebuffer(GL_FRAMEBUFFER, scene.framebuffer);
        GLint type = GL_NONE, name = 0;
        attachment_of(GL_DEPTH_ATTACHMENT, &type, &name);
        if (type == GL_TEXTURE && alias_scene_color(scene.framebuffer)) {
            *source = Source{GLuint(name), {scene.viewport[0], scene.viewport[1]}, scene_color_fbo_.get()};
            return true;
        }
    }
    // The shells test against the reduced depth as depth: only the GPU's
    // reduce writes it.
    if (read_back_ && !depth_test && read_back(scene)) {
        *source = Source{packed_depth_.get(), {0, 0}, scene.framebuffer, true};
        return true;
    }
    if (!copy_scene_depth(scene)) return false;
    *source = Source{scene_depth_.get(), {0, 0}, scene.framebuffer};
    return true;
}

void FurTarget::upload_rects(const gl::PassState& scene, const std::vector<PixelRect>& rects) {
    const int w = scene.viewport[2], h = scene.viewport[3];
    const float rx = float(w) / float(width_), ry = float(h) / float(height_);
    rects_.assign(rects.begin(), rects.end());
    if (rects_.empty()) rects_.push_back({0, 0, w, h});
    vertices_.clear();
    for (const PixelRect& r : rects_) push_rect(float(r.x0), float(r.y0), float(r.x1), float(r.y1), &vertices_);
    composite_vertices_ = int(vertices_.size() / 2);
    // The reduction under each rectangle and the texels its taps reach
    // (overlaps only write the same depth twice).
    low_rects_.clear();
    for (const PixelRect& r : rects_) {
        const float x0 = std::max(0.0f, std::floor(float(r.x0) / rx) - kReduceMargin);
        const float y0 = std::max(0.0f, std::floor(float(r.y0) / ry) - kReduceMargin);
        const float x1 = std::min(float(width_), std::ceil(float(r.x1) / rx) + kReduceMargin);
        const float y1 = std::min(float(height_), std::ceil(float(r.y1) / ry) + kReduceMargin);
        push_rect(x0, y0, x1, y1, &vertices_);
        low_rects_.push_back({int(x0), int(y0), int(x1), int(y1)});
    }
    reduce_vertices_ = int(vertices_.size() / 2) - composite_vertices_;
    glBindBuffer(GL_ARRAY_BUFFER, quad_vertices_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_.size() * sizeof(float)), vertices_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void FurTarget::reduce_read_back() {
    near_texels_.resize(std::size_t(width_) * std::size_t(height_) * 2);
    const PackedDepth depth{packed_.data(), packed_width_, packed_height_};
    glBindTexture(GL_TEXTURE_2D, near_.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, width_);
    for (const PixelRect& r : low_rects_) {
        nearest_depth_.run(depth, width_, height_, r, projection22_, projection32_, near_texels_.data());
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, r.x0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, r.y0);
        glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RG, GL_FLOAT, near_texels_.data());
    }
    for (GLenum p : {GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS}) glPixelStorei(p, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void FurTarget::reduce(const gl::PassState& scene, bool shells) {
    // A transparent colour; the nearest scene depth under each pixel, as a
    // colour the march and the composite read (floats, no depth unpacking)
    // and, for the shells' depth test, as depth.
    gl::apply(gl::target_state(color_fbo_.get(), width_, height_));
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    if (source_.packed) return reduce_read_back();
    gl::PassState reduce = gl::target_state(shells ? near_depth_fbo_.get() : near_fbo_.get(), width_, height_);
    reduce.depth_test = gl::DepthTest::Off;
    reduce.depth_write = false;
    gl::apply(reduce);
    if (shells) { // GL writes depth only with the test on
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glDepthMask(GL_TRUE);
    }
    bind_texture(kSceneDepthUnit, source_.depth);
    glBindSampler(kSceneDepthUnit, depth_sampler_.get());
    const gl::Program& program = shells ? reduce_depth_ : reduce_;
    glUseProgram(program.get());
    const float rx = float(scene.viewport[2]) / float(width_), ry = float(scene.viewport[3]) / float(height_);
    glUniform2f(gl::uniform(program, "u_ratio"), rx, ry);
    glUniform2f(gl::uniform(program, "u_size"), float(width_), float(height_));
    glUniform2i(gl::uniform(program, "u_depth_origin"), source_.origin[0], source_.origin[1]);
    glUniform2i(gl::uniform(program, "u_last"), scene.viewport[2] - 1, scene.viewport[3] - 1);
    glUniform1i(gl::uniform(program, "u_span"), int(std::ceil(std::max(rx, ry))));
    glBindVertexArray(quads_.get());
    glDrawArrays(GL_TRIANGLES, composite_vertices_, reduce_vertices_);
    glBindVertexArray(0);
    glBindSampler(kSceneDepthUnit, 0);
}

bool FurTarget::begin(const gl::PassState& scene, float scale, const std::vector<PixelRect>& rects, bool depth_test,
                      gl::PassState* shells) {
    if (!find_source(scene, depth_test, &source_)) return false;
    int lw = 0, lh = 0;
    scaled_size(scene.viewport[2], scene.viewport[3], scale, &lw, &lh);
    make_storage(lw, lh);
    upload_rects(scene, rects);
    reduce(scene, depth_test);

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

void FurTarget::trim_to_coverage(const gl::PassState& scene, int tile) {
    // After the coat's draw (the read waits for it, as the composite's
    // texture reads would): only the tiles whose taps reach coverage.
    coverage_.resize(std::size_t(width_) * std::size_t(height_) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, color_fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, coverage_.data());
    coverage_tiles_.build(coverage_.data(), width_, height_, scene.viewport[2], scene.viewport[3]);
    coverage_tiles_.parts(rects_, tile, &parts_);
    vertices_.clear();
    for (const PixelRect& r : parts_) push_rect(float(r.x0), float(r.y0), float(r.x1), float(r.y1), &vertices_);
    composite_vertices_ = int(vertices_.size() / 2);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vertices_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices_.size() * sizeof(float)), vertices_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void FurTarget::composite(const gl::PassState& scene, int coverage_tile) {
    if (coverage_tile > 0) trim_to_coverage(scene, coverage_tile);
    if (source_.packed) upload_packed(coverage_tile > 0 ? parts_ : rects_);
    if (composite_vertices_ == 0) {
        glBindFramebuffer(GL_FRAMEBUFFER, scene.framebuffer);
        return;
    }
    gl::PassState s = scene;
    s.framebuffer = source_.draw;
    s.depth_test = gl::DepthTest::Off;
    s.depth_write = false;
    s.cull = gl::Cull::Off;
    s.blend = gl::Blend::Premultiplied;
    gl::apply(s);
    bind_texture(kSceneDepthUnit, source_.depth);
    glBindSampler(kSceneDepthUnit, depth_sampler_.get());
    bind_texture(kFurUnit, color_.get());
    bind_texture(kFurNearUnit, near_.get());
    const gl::Program& program = source_.packed ? composite_packed_ : composite_;
    glUseProgram(program.get());
    glUniform2f(gl::uniform(program, "u_ratio"), float(scene.viewport[2]) / float(width_),
                float(scene.viewport[3]) / float(height_));
    glUniform2f(gl::uniform(program, "u_size"), float(scene.viewport[2]), float(scene.viewport[3]));
    glUniform2f(gl::uniform(program, "u_origin"), float(scene.viewport[0]), float(scene.viewport[1]));
    glUniform2i(gl::uniform(program, "u_depth_origin"), source_.origin[0], source_.origin[1]);
    glBindVertexArray(quads_.get());
    glDrawArrays(GL_TRIANGLES, 0, composite_vertices_);
    glBindVertexArray(0);
    glBindSampler(kSceneDepthUnit, 0);
    for (GLuint unit : {kFurNearUnit, kFurUnit, kSceneDepthUnit}) bind_texture(unit, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, scene.framebuffer); // whatever draws next draws there
}

} // namespace tribbles
