#include "render/shadow_pass.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "light/shadow_map_size.h"
#include "render/shadow_receiver.h"

namespace tribbles {
namespace {

struct alignas(16) ShadowBlock { // std140, matches `uniform Shadow` in shaders/shadow.glsl
    glm::mat4 light_view_projection;
    glm::vec4 map_info; // on this frame, size, 1/size, unused
    glm::vec4 bias;     // normal offset (metres)
    glm::vec4 slope_u, slope_v; // light right / up scaled by window size over depth range
};

// Copies a whole depth map between textures (ARB_copy_image: a memcpy on
// llvmpipe); false where the context cannot, and the static cache is off.
bool copy_map(GLuint from, GLuint to, int size) {
    if (!GLEW_ARB_copy_image && !GLEW_VERSION_4_3) return false;
    glCopyImageSubData(from, GL_TEXTURE_2D, 0, 0, 0, 0, to, GL_TEXTURE_2D, 0, 0, 0, 0, size, size, 1);
    return true;
}

gl::Texture make_depth_texture(int size, const char* label) {
    gl::Texture t = gl::make_texture(GL_TEXTURE_2D, label);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, size, size, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
    // Bilinear, one level: complete (glCopyImageSubData refuses incomplete textures).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

} // namespace

void attach_shadow_receiver(GLuint program) {
    const GLuint block = glGetUniformBlockIndex(program, "Shadow");
    if (block != GL_INVALID_INDEX) glUniformBlockBinding(program, block, kShadowBinding);
    const GLint sampler = glGetUniformLocation(program, "u_shadow_map");
    if (sampler >= 0) {
        glUseProgram(program);
        glUniform1i(sampler, kShadowTextureUnit);
        glUseProgram(0);
    }
}

std::vector<std::string> shadow_receiver_defines(bool shadows_enabled, int pcf) {
    return {"SHADOW_PCF " + std::to_string(shadows_enabled ? std::clamp(pcf, 1, 7) : 0)};
}

bool ShadowPass::init(const ShadowPassDesc& desc, std::string* error) {
    desc_ = desc;
    const ShadowTunables& settings = desc.tunables;
    settings_ = settings;
    receivers_have_shadows_ = settings.enabled;
    uniforms_ = gl::make_buffer(GL_UNIFORM_BUFFER, "shadow uniforms");
    glBufferData(GL_UNIFORM_BUFFER, sizeof(ShadowBlock), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    return !settings.enabled || ensure_map(settings.size, error);
}

bool ShadowPass::ensure_map(int size, std::string* error) {
    if (depth_ && size == map_size_) return true;
    have_map_ = static_valid_ = false;
    static_depth_.reset();
    depth_ = make_depth_texture(size, "shadow map");
    // Hardware comparison with bilinear filtering: each lookup is a 2x2 PCF.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    // Outside the fitted window nothing casts: the border reads as far away.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1, 1, 1, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glBindTexture(GL_TEXTURE_2D, 0);

    if (!fbo_) fbo_ = gl::make_framebuffer("shadow map");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.get(), 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, gl::screen_framebuffer());
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        char text[128];
        std::snprintf(text, sizeof text, "the %dx%d shadow map framebuffer is incomplete (status 0x%04x)", size, size,
                      unsigned(status));
        *error = text;
        depth_.reset();
        return false;
    }
    map_size_ = size;
    return true;
}

bool ShadowPass::unchanged_since_last_render(const FrameView& view) {
    // Everything the map's pixels depend on, compared exactly: the frustum,
    // the caster-side bias, and every body's pose plus what moves its hair
    // (beat, gravity, mean velocity). A caster that animates on anything
    // else (the clock) must add it here.
    key_.clear();
    const float* m = &frustum_.view_projection[0][0];
    key_.insert(key_.end(), m, m + 16);
    key_.insert(key_.end(), {settings_.slope_bias, settings_.constant_bias, float(map_size_), view.beat,
                             view.gravity.x, view.gravity.y, view.gravity.z});
    for (const BodyInstance& b : view.bodies)
        key_.insert(key_.end(), {b.position.x, b.position.y, b.position.z, b.radius, b.orientation.x, b.orientation.y,
                                 b.orientation.z, b.orientation.w, b.velocity_mean.x, b.velocity_mean.y,
                                 b.velocity_mean.z});
    const bool same = have_map_ && key_.size() == last_key_.size() &&
                      std::memcmp(key_.data(), last_key_.data(), key_.size() * sizeof(float)) == 0;
    std::swap(key_, last_key_);
    return same;
}

bool ShadowPass::begin(const FrameView& view, const ShadowTunables& settings) {
    settings_ = settings;
    // Receivers built without the lookup would never read the map.
    settings_.enabled = settings.enabled && receivers_have_shadows_;
    if (!settings_.enabled) {
        have_map_ = false;
        return false;
    }
    ++stats_.frames;
    if (lender_) { // its map of this frame: nothing to fit or draw
        frustum_ = lender_->frustum_;
        map_size_ = lender_->map_size_;
        return false;
    }
    std::string error;
    const int size = shadow_map_size(settings.size, settings.texels_per_pixel, view.width, view.height);
    if (!ensure_map(size, &error)) { // said once; the receivers then see full light
        std::fprintf(stderr, "tribbles: %s; shadows are off\n", error.c_str());
        settings_.enabled = receivers_have_shadows_ = false;
        return false;
    }

    spheres_.clear();
    for (const BodyInstance& b : view.bodies) spheres_.push_back(glm::vec4(b.position, b.radius));
    ShadowFitInput in;
    in.direction_to_light = view.light_direction;
    in.camera_view_projection = view.projection * view.view;
    in.room = desc_.room_bounds;
    in.spheres = spheres_.data();
    in.sphere_count = spheres_.size();
    in.sphere_margin = desc_.caster_margin;
    in.map_size = map_size_;
    frustum_ = fit_shadow_frustum(in);
    if (frustum_.empty) {
        ++stats_.nothing_visible;
        return false;
    }
    if (settings.cache && unchanged_since_last_render(view)) {
        ++stats_.cached;
        return false;
    }
    if (!settings.cache) have_map_ = false;

    caster_state_ = gl::target_state(fbo_.get(), map_size_, map_size_);
    caster_state_.color_write = false;
    // Slope-scaled bias: each caster's depth is pushed away from the light by
    // its own depth slope (plus a little), so a lit surface that is its own
    // caster does not shadow itself between texel centres.
    caster_state_.depth_offset = true;
    caster_state_.offset_factor = settings.slope_bias;
    caster_state_.offset_units = settings.constant_bias;
    gl::apply(caster_state_);
    start_map();
    ++stats_.renders;
    stats_.texel_mm += 1000.0 * std::max(frustum_.texel_size.x, frustum_.texel_size.y);
    return true;
}

void ShadowPass::start_map() {
    const StaticDepthKey key{frustum_.view_projection, settings_.slope_bias, settings_.constant_bias, map_size_};
    const bool repeated = same_static_depth(static_key_, key);
    static_restored_ = settings_.static_cache && static_valid_ && repeated &&
                       copy_map(static_depth_.get(), depth_.get(), map_size_);
    if (static_restored_) {
        ++stats_.static_kept;
        return;
    }
    // Kept only once a frustum repeats: in a flight it never does, and
    // copying every frame would cost without ever paying.
    static_valid_ = static_valid_ && repeated;
    static_copy_wanted_ = settings_.static_cache && repeated;
    static_key_ = key;
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
}

void ShadowPass::static_casters_drawn() {
    if (!static_copy_wanted_) return;
    static_copy_wanted_ = false;
    if (!static_depth_) {
        static_depth_ = make_depth_texture(map_size_, "static shadow depth");
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    static_valid_ = copy_map(depth_.get(), static_depth_.get(), map_size_);
}

void ShadowPass::read_map(std::vector<std::uint16_t>* out) const {
    out->clear();
    if (!depth_) return;
    out->resize(std::size_t(map_size_) * std::size_t(map_size_));
    glBindTexture(GL_TEXTURE_2D, depth_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, out->data());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void ShadowPass::count_casters(int drawn, int culled) {
    stats_.casters_drawn += drawn;
    stats_.casters_culled += culled;
}

void ShadowPass::end() {
    have_map_ = settings_.cache;
}

void ShadowPass::bind_for_receivers() {
    ShadowBlock b;
    const GLuint map = lender_ ? lender_->depth_.get() : depth_.get();
    const bool on = settings_.enabled && map && !frustum_.empty;
    b.light_view_projection = frustum_.view_projection;
    b.map_info = glm::vec4(on ? 1.0f : 0.0f, float(map_size_), map_size_ ? 1.0f / map_size_ : 0.0f, 0.0f);
    b.bias = glm::vec4(settings_.normal_bias * std::max(frustum_.texel_size.x, frustum_.texel_size.y), 0, 0, 0);
    // Map depth is (near - z) / range and uv is (x - x0) / width, so a
    // receiver plane with light-space normal n changes depth by
    // (n.x width du + n.y height dv) / (n.z range).
    const float range = std::max(frustum_.near_z - frustum_.far_z, 1e-3f);
    b.slope_u = glm::vec4(frustum_.basis.right * (frustum_.window_size.x / range), 0);
    b.slope_v = glm::vec4(frustum_.basis.up * (frustum_.window_size.y / range), 0);
    glBindBuffer(GL_UNIFORM_BUFFER, uniforms_.get());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof b, &b);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, kShadowBinding, uniforms_.get());
    glActiveTexture(GL_TEXTURE0 + kShadowTextureUnit);
    glBindTexture(GL_TEXTURE_2D, on ? map : 0);
    glActiveTexture(GL_TEXTURE0);
}

} // namespace tribbles
