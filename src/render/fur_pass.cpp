#include "render/fur_pass.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/frustum.h"
#include "fur/coat_color.h"
#include "fur/fur_self_shadow.h"
#include "fur/hair_layout.h"
#include "fur/shell_mesh_lod.h"
#include "render/frame_uniforms.h"
#include "render/scaled_target.h"

namespace tribbles {
namespace {

// Quads per cube edge of a near shell: fur's fuzzy silhouette hides facets,
// and every shell vertex is shaded once per shell, so shells are coarser than
// the core (16); kShellMeshLevels[0] = 10 gives 726 vertices a shell. Far
// tribbles get coarser ones (fur/shell_mesh_lod.h).
constexpr GLuint kHairUnit = 0;
// The reduced target's work is rounded out to tiles of this many pixels.
constexpr int kScreenTile = 16;

// The shading terms the lit program compiles in (shaders/fur_shading.glsl):
// llvmpipe runs both sides of a branch, so an unused term costs nothing
// only when it is not compiled at all.
std::vector<std::string> shading_defines(const FurTunables& t) {
    std::vector<std::string> d;
    if (t.sky) d.push_back("FUR_SKY 1");
    if (t.hair_hue > 0) d.push_back("FUR_HAIR_HUE 1");
    if (t.self_shadow > 0) d.push_back("FUR_SELF_SHADOW " + std::to_string(t.self_shadow));
    if (t.rim > 0) d.push_back("FUR_RIM 1");
    return d;
}

} // namespace

bool FurPass::init(const FurPassDesc& desc, std::string* error) {
    desc_ = desc;
    lod_.enabled = desc.tunables.lod;
    lod_.max_shells = float(desc.tunables.shells);
    lod_.shells_per_pixel = desc.tunables.lod_shells_per_pixel;
    lod_.min_shells = float(desc.tunables.lod_min_shells);
    bend_.tremble = desc.tunables.tremble;
    std::vector<std::string> lit_defines = desc.receiver_defines;
    // The shells look the shadow up per vertex, blurred across a triangle
    // anyway: fur.shadow_pcf may filter it with fewer taps than the room.
    for (std::string& d : lit_defines)
        if (desc.tunables.shadow_pcf > 0 && d.rfind("SHADOW_PCF ", 0) == 0 && d != "SHADOW_PCF 0")
            d = "SHADOW_PCF " + std::to_string(desc.tunables.shadow_pcf);
    for (const std::string& d : shading_defines(desc.tunables)) lit_defines.push_back(d);
    std::vector<std::string> shell_defines = lit_defines; // the fins light every fragment
    if (desc.tunables.vertex_light) shell_defines.push_back("FUR_VERTEX_LIGHT 1");
    program_ = gl::build_program({desc.shader_dir, "fur", shell_defines}, error);
    if (!program_) return false;
    // With fur.shadow_solid the shadow shells draw as a solid coat (and with
    // fur.shadow_rims the rims of the shells above it, render/fur_rim_caster.h),
    // else as shells.
    if (desc.tunables.shadow_solid > 0) {
        depth_solid_program_ =
            gl::build_program({desc.shader_dir, "fur", {"FUR_DEPTH_ONLY 1", "FUR_DEPTH_SOLID 1"}}, error);
        if (!depth_solid_program_) return false;
    } else {
        depth_program_ = gl::build_program({desc.shader_dir, "fur", {"FUR_DEPTH_ONLY 1"}}, error);
        if (!depth_program_) return false;
    }

    instances_ = gl::make_buffer(GL_ARRAY_BUFFER, "fur instances");
    for (int level = 0; level < kShellMeshLevelCount; ++level) {
        const MeshData sphere = make_cube_sphere(kShellMeshLevels[level]);
        shells_[level].face_vertices = int(sphere.vertices.size() / 6);
        shells_[level].mesh = gl::upload_mesh(sphere, "fur shell");
        glBindVertexArray(shells_[level].mesh.vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
        gl::enable_instance_attributes(instance_layout::kFurLayout);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (depth_solid_program_ && desc.tunables.shadow_rims && !rim_.init(desc.shader_dir, instances_.get(), error))
        return false;

    // The hair layout: six layers, one per cube-sphere face, mipmapped and
    // linearly filtered (the seed's advice for softer fur).
    const HairLayout layout = generate_hair_layout({});
    hair_ = gl::make_texture(GL_TEXTURE_2D_ARRAY, "hair layout");
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA16, layout.size, layout.size, 6, 0, GL_RGBA, GL_UNSIGNED_SHORT,
                 layout.texels.data());
    gl::finish_mipmapped_texture(GL_TEXTURE_2D_ARRAY, GL_CLAMP_TO_EDGE, desc.tunables.hair_trilinear);
    if (desc.tunables.fins > 0 && !fins_.init({desc.shader_dir, lit_defines, &layout, desc.tunables.fins}, error))
        return false;
    // The march draws the coat only where it can stand for the shells: the
    // marched self-shadow reads a shell's screen derivatives, and fins are
    // drawn with the shells.
    const bool march = desc.tunables.march > 0 && desc.tunables.self_shadow <= 1 && !fins_;
    if (march && !march_.init(desc.shader_dir, lit_defines, desc.tunables, error)) return false;

    set_constant_uniforms(layout);
    return reduced_.init(desc.shader_dir, error); // also when fur.scale is 1: a panel may lower it
}

// The uniforms every program of the pass keeps for its lifetime.
void FurPass::set_constant_uniforms(const HairLayout& layout) {
    const FurPassDesc& desc = desc_;
    std::vector<const gl::Program*> programs = {&program_};
    const gl::Program* depth_programs[] = {&depth_program_, &depth_solid_program_, &rim_.program()};
    for (const gl::Program* p : depth_programs)
        if (*p) programs.push_back(p);
    if (fins_) programs.push_back(&fins_.program());
    for (const gl::Program* p : march_.programs())
        if (march_ && p) programs.push_back(p);
    for (const gl::Program* p : programs) {
        FrameUniforms::attach(*p);
        glUseProgram(p->get());
        glUniform1i(gl::uniform(*p, "u_hair"), kHairUnit);
        glUniform1f(gl::uniform(*p, "u_core"), desc.shape.core_fraction);
        glUniform1f(gl::uniform(*p, "u_depth"), desc.shape.depth_fraction);
        glUniform1f(gl::uniform(*p, "u_max_bend"), bend_.max_bend);
        glUniform1f(gl::uniform(*p, "u_tremble"), bend_.tremble);
        glUniform1f(gl::uniform(*p, "u_max_inward"), kMaxInwardBend);
    }
    face_vertices_uniform_[0] = gl::uniform(program_, "u_face_vertices");
    if (depth_program_) face_vertices_uniform_[1] = gl::uniform(depth_program_, "u_face_vertices");
    set_shading_uniforms(program_, layout);
    if (fins_) set_shading_uniforms(fins_.program(), layout);
    for (const gl::Program* p : march_.programs())
        if (march_ && p) set_shading_uniforms(*p, layout);
    glUseProgram(0);
}

void FurPass::set_shading_uniforms(const gl::Program& program, const HairLayout& layout) {
    const FurTunables& t = desc_.tunables;
    glUseProgram(program.get());
    glUniform1f(gl::uniform(program, "u_hair_hue"), t.hair_hue * 0.017453293f);
    glUniform1f(gl::uniform(program, "u_hair_saturation"), kHairSaturationSpread);
    glUniform1f(gl::uniform(program, "u_rim"), t.rim);
    CoatMedium medium;
    medium.reference_shells = desc_.reference_shells;
    glUniform1f(gl::uniform(program, "u_extinction"), medium.light_loss * medium.reference_shells);
    if (t.self_shadow == 1) {
        const auto depth = coat_optical_depth(layout, medium);
        glUniform1fv(gl::uniform(program, "u_optical_depth"), kOpticalDepthSamples, depth.data());
    }
}

void FurPass::fill_instances(const FrameView& view, const glm::mat4* light_vp, int shadow_width, float pixel_scale,
                             bool per_tribble, InstanceList* out) {
    const bool shadow = light_vp != nullptr;
    const Frustum frustum = Frustum::from_matrix(shadow ? *light_vp : view.projection * view.view);
    const float focal = view.projection[1][1] * 0.5f * float(view.height) * pixel_scale;
    // Shadow texels per metre of the light's orthographic projection.
    const float texels_per_metre =
        shadow ? 0.5f * float(shadow_width) * glm::length(glm::vec3((*light_vp)[0][0], (*light_vp)[1][0], (*light_vp)[2][0]))
               : 0.0f;
    // Bound of a furry tribble: core + fur + the longest bend.
    const float bound = desc_.shape.core_fraction + desc_.shape.depth_fraction * (1 + bend_.max_bend);
    const glm::vec3 forward(-view.view[0][2], -view.view[1][2], -view.view[2][2]);
    // The solid coat without rims: fur.vert keeps only the shell within half
    // a slab of the coat's height and sends every other shell's vertices
    // outside the clip volume, so those need not be sent at all (kept with a
    // margin: the shader's test decides).
    const bool coat_only = shadow && depth_solid_program_ && !rim_;

    // Room for every tribble at the most shells once, so no frame allocates
    // when the camera comes close or the crowd comes into view.
    const std::size_t most = view.bodies.size() * std::size_t(shell_instances(lod_.max_shells));
    if (out->data.capacity() < most) out->data.reserve(most);
    if (visible_.capacity() < view.bodies.size()) visible_.reserve(view.bodies.size());
    visible_.clear();
    for (int i = 0; i < int(view.bodies.size()); ++i) {
        const BodyInstance& b = view.bodies[std::size_t(i)];
        if ((shadow || desc_.cull) && !frustum.intersects_sphere(b.position, b.radius * bound)) continue;
        const float depth = glm::dot(b.position - view.eye, forward);
        const float distance = std::max(glm::distance(b.position, view.eye) - b.radius * bound, 1e-3f);
        float shells = fur_shell_count(b.radius * desc_.shape.depth_fraction, distance, focal, lod_);
        if (shadow) shells = std::min(shells, float(desc_.tunables.shadow_shells));
        const float radius_px = b.radius * bound * (shadow ? texels_per_metre : focal / distance);
        const float mesh_error = shadow ? desc_.tunables.shadow_mesh_error : desc_.tunables.mesh_error_px;
        visible_.push_back({depth, i, shells, shell_mesh_level(radius_px, mesh_error)});
    }
    // Back to front, so nearer fur blends over farther fur.
    std::sort(visible_.begin(), visible_.end(), [](const Visible& a, const Visible& b) { return a.depth > b.depth; });

    out->data.clear();
    out->count = 0;
    out->shells = 0;
    if (out->runs.capacity() < view.bodies.size()) out->runs.reserve(view.bodies.size()); // at most one a tribble
    out->runs.clear();
    for (const Visible& v : visible_) {
        const BodyInstance& b = view.bodies[std::size_t(v.body)];
        const glm::vec3 bend = fur_bend(view.gravity, b.velocity_mean, b.orientation, bend_);
        const float exponent = desc_.reference_shells / v.shells;
        out->shells += shell_instances(v.shells);
        const int n = per_tribble ? 1 : shell_instances(v.shells);
        const float slab = 1.0f / v.shells, coat = std::floor(desc_.tunables.shadow_solid / slab + 1e-3f) * slab;
        // Consecutive tribbles of one tessellation are one draw.
        if (out->runs.empty() || out->runs.back().level != v.level) out->runs.push_back({v.level, out->count, 0});
        int pushed = 0;
        const glm::quat& q = b.orientation;
        const glm::vec3 color = desc_.tunables.palettes ? coat_color(b.id, b.color) : b.color;
        // Inner to outer; into the shadow map outer to inner, nearest the
        // light first, so the depth test rejects what is behind before it
        // is shaded (the nearest depth is the same in any order).
        for (int k = 0; k < n; ++k) {
            const int s = shadow ? n - 1 - k : k;
            const float height = per_tribble ? v.shells : shell_height(s, v.shells);
            const float fade = per_tribble ? 1.0f : shell_fade(s, v.shells);
            if (coat_only && std::abs(height - coat) > 0.75f * slab) continue;
            ++pushed;
            out->data.push_back({glm::vec4(b.position, b.radius), glm::vec4(q.x, q.y, q.z, q.w), glm::vec4(bend, height),
                                 glm::vec4(color, fade), glm::vec4(exponent, 0.0f, 1.0f / v.shells, 0.0f)});
        }
        out->runs.back().count += pushed;
        out->count += pushed;
    }
}

void FurPass::draw_instances(const gl::Program& program, const InstanceList& list, RenderCounters* counters) {
    glUseProgram(program.get());
    const GLint face_vertices = &program == &program_ ? face_vertices_uniform_[0]
                                : &program == &depth_program_ ? face_vertices_uniform_[1] : -1;
    glActiveTexture(GL_TEXTURE0 + kHairUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, hair_.get());
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list.data.size() * sizeof(FurInstanceRecord)), list.data.data(),
                 GL_STREAM_DRAW);
    for (const Run& run : list.runs) {
        const ShellMesh& shell = shells_[run.level];
        glBindVertexArray(shell.mesh.vao.get());
        glUniform1i(face_vertices, shell.face_vertices);
        if (desc_.tunables.instanced) {
            // No base instance in GL 3.3: the attributes start at the run's first record.
            gl::point_instance_attributes(instance_layout::kFurLayout, std::size_t(run.first));
            glDrawElementsInstanced(GL_TRIANGLES, shell.mesh.index_count, GL_UNSIGNED_INT, nullptr, run.count);
            counters->draw_calls += 1;
        } else {
            // The 2007 way: one draw call per shell (re-pointing the instance
            // attributes at each shell's record).
            for (int i = run.first; i < run.first + run.count; ++i) {
                gl::point_instance_attributes(instance_layout::kFurLayout, std::size_t(i));
                glDrawElementsInstanced(GL_TRIANGLES, shell.mesh.index_count, GL_UNSIGNED_INT, nullptr, 1);
            }
            counters->draw_calls += run.count;
        }
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void FurPass::draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters) {
    main_.count = 0;
    if (!desc_.tunables.enabled) return;
    const int height = target.viewport[3];
    const float scale = scene_scale(height, desc_.tunables.scale, desc_.tunables.scale_min_height);
    int reduced_width = 0, reduced_height = height;
    if (scale < 1) scaled_size(target.viewport[2], height, scale, &reduced_width, &reduced_height);
    const bool want_march = bool(march_);
    fill_instances(view, nullptr, 0, float(reduced_height) / float(height), want_march, &main_);
    if (main_.count == 0) return; // nothing in view: no depth copy, no composite
    set_hair_lod_bias(float(reduced_height) / float(height));
    gl::PassState s = target;
    s.blend = gl::Blend::Over; // destination alpha stays 1 (the frame is opaque)
    reduced_.read_depth_back(desc_.tunables.scale_read_back ? &view.projection : nullptr);
    const bool reduced = scale < 1 && reduced_.begin(target, scale, screen_rects(view, target), !want_march, &s);
    // The march tests against a copy of the depth (in the reduced target
    // its own); where the frame's can be neither read nor copied (a
    // window's own framebuffer), the shells draw at full resolution.
    const bool march = want_march && (reduced || reduced_.copy_scene_depth(target));
    if (march != want_march || reduced != (scale < 1)) {
        fill_instances(view, nullptr, 0, 1.0f, march, &main_);
        set_hair_lod_bias(1.0f);
    }
    counters->shells_drawn += main_.shells;
    s.depth_test = gl::DepthTest::LessEqual;
    s.depth_write = false; // shells blend; they never hide each other by depth
    if (march) {
        draw_march(s, reduced, view.beat, counters);
    } else {
        gl::apply(s);
        // Fins first: the shells' semi-transparent hair above a fin's root lies
        // in front of it at a silhouette, and neither writes depth.
        fins_.draw(main_.data, s, hair_.get(), counters);
        gl::apply(s); // the fins draw both sides
        draw_instances(program_, main_, counters);
    }
    if (reduced) reduced_.composite(target, desc_.tunables.scale_tile);
}

void FurPass::set_hair_lod_bias(float scale) {
    // The frame's own share, not fur.scale: a frame below
    // fur.scale_min_height draws at full resolution and needs no bias.
    const float bias = scale < 1 ? desc_.tunables.scale_sharpen * std::log2(scale) : 0.0f;
    if (bias == hair_lod_bias_) return;
    hair_lod_bias_ = bias;
    std::vector<const gl::Program*> lit = {&program_, fins_ ? &fins_.program() : nullptr};
    if (march_)
        for (const gl::Program* p : march_.programs()) lit.push_back(p);
    for (const gl::Program* p : lit) {
        if (!p) continue;
        glUseProgram(p->get());
        glUniform1f(gl::uniform(*p, "u_hair_lod_bias"), bias);
    }
}

const std::vector<PixelRect>& FurPass::screen_rects(const FrameView& view, const gl::PassState& target) {
    const int w = target.viewport[2], h = target.viewport[3];
    // The march's proxy bound (fur_march.vert) at the strongest beat.
    const float bound =
        (desc_.shape.core_fraction + desc_.shape.depth_fraction * (1 + bend_.max_bend + 1.42f * bend_.tremble)) * 1.01f;
    tiles_.reset(w, h, kScreenTile);
    for (const Visible& v : visible_) {
        const BodyInstance& b = view.bodies[std::size_t(v.body)];
        tiles_.mark(sphere_pixel_rect(view.view, view.projection, b.position, b.radius * bound, w, h));
    }
    tiles_.rects(&rects_);
    return rects_;
}

void FurPass::draw_march(const gl::PassState& shells, bool reduced, float beat, RenderCounters* counters) {
    // Reduced: its nearest depth, read while drawing its colour alone. Full
    // resolution: the depth test against a proxy's nearest point only
    // rejects a hidden quad early; each sample is tested against the copy.
    if (reduced)
        march_.draw(main_.data, beat, reduced_.color_only(shells), hair_.get(), reduced_.reduced_depth(), counters);
    else march_.draw(main_.data, beat, shells, hair_.get(), reduced_.scene_depth(), counters);
}

void FurPass::draw_depth(const FrameView& view, const gl::PassState& target, const glm::mat4& light_view_projection,
                         RenderCounters* counters) {
    // Tribbles outside the light's frustum cast nothing onto what is seen;
    // the shell count is the main pass's, capped at the shadow budget.
    if (!desc_.tunables.enabled) return;
    fill_instances(view, &light_view_projection, target.viewport[2], 1.0f, false, &shadow_);
    if (shadow_.count > 0) {
        // Back faces culled (the caster state): only the side facing the
        // light; the far side of a closed shell lies in the core's own
        // shadow, and drawing it doubled the pass's cost.
        gl::apply(target);
        const gl::Program& shells = depth_solid_program_ ? depth_solid_program_ : depth_program_;
        glUseProgram(shells.get());
        glUniformMatrix4fv(gl::uniform(shells, "u_caster_view_projection"), 1, GL_FALSE, &light_view_projection[0][0]);
        glUniform1f(gl::uniform(shells, "u_solid_height"), desc_.tunables.shadow_solid);
        draw_instances(shells, shadow_, counters);
        if (rim_) { // the instances and the hair are bound by now
            rim_.draw(target, light_view_projection, desc_.tunables.shadow_solid, desc_.tunables.shadow_mesh_error,
                      shadow_.count);
            counters->draw_calls += 1;
        }
    }
}

} // namespace tribbles
