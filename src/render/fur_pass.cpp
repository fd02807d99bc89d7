#include "render/fur_pass.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "camera/frustum.h"
#include "core/settings.h"
#include "fur/hair_layout.h"
#include "render/frame_uniforms.h"

namespace tribbles {
namespace {

// Quads per cube edge of a shell: fur's fuzzy silhouette hides facets, and
// every shell vertex is shaded once per shell, so shells are coarser than the
// core (16). 10 gives 726 vertices a shell.
constexpr int kShellSubdivisions = 10;
// Per instance: position+radius, orientation, bend+height, colour+fade, alpha exponent.
constexpr int kFloatsPerInstance = 20;
constexpr GLuint kHairUnit = 0;

} // namespace

FurPassDesc fur_pass_desc_from(const Settings& s, const std::string& shader_dir) {
    FurPassDesc d;
    d.shader_dir = shader_dir;
    d.lod.enabled = s.get_bool("fur.lod");
    d.lod.max_shells = s.get_float("fur.shells");
    d.lod.shells_per_pixel = s.get_float("fur.lod_shells_per_pixel");
    d.lod.min_shells = s.get_float("fur.lod_min_shells");
    d.shadow_shells = s.get_float("fur.shadow_shells");
    d.instanced = s.get_bool("fur.instanced");
    d.cull = s.get_bool("cull.enabled");
    d.enabled = s.get_bool("fur.enabled");
    d.bend.tremble = s.get_float("fur.tremble");
    return d;
}

bool FurPass::init(const FurPassDesc& desc, std::string* error) {
    desc_ = desc;
    program_ = gl::build_program({desc.shader_dir, "fur", desc.receiver_defines}, error);
    if (!program_) return false;
    depth_program_ = gl::build_program({desc.shader_dir, "fur", {"FUR_DEPTH_ONLY 1"}}, error);
    if (!depth_program_) return false;

    const MeshData sphere = make_cube_sphere(kShellSubdivisions);
    face_vertices_ = int(sphere.vertices.size() / 6);
    shell_ = gl::upload_mesh(sphere, "fur shell");
    glBindVertexArray(shell_.vao.get());
    instances_ = gl::make_buffer(GL_ARRAY_BUFFER, "fur instances");
    for (GLuint i = 0; i < 5; ++i) {
        const GLuint location = gl::attrib::kFirstInstance + i;
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, kFloatsPerInstance * sizeof(float),
                              reinterpret_cast<void*>(i * 4 * sizeof(float)));
        glVertexAttribDivisor(location, 1);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    // The hair layout: six layers, one per cube-sphere face, mipmapped and
    // linearly filtered (the seed's advice for softer fur).
    const HairLayout layout = generate_hair_layout({});
    hair_ = gl::make_texture(GL_TEXTURE_2D_ARRAY, "hair layout");
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA16, layout.size, layout.size, 6, 0, GL_RGBA, GL_UNSIGNED_SHORT,
                 layout.texels.data());
    glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);

    for (const gl::Program* p : {&program_, &depth_program_}) {
        FrameUniforms::attach(*p);
        glUseProgram(p->get());
        glUniform1i(gl::uniform(*p, "u_hair"), kHairUnit);
        glUniform1i(gl::uniform(*p, "u_face_vertices"), face_vertices_);
        glUniform1f(gl::uniform(*p, "u_core"), desc.shape.core_fraction);
        glUniform1f(gl::uniform(*p, "u_depth"), desc.shape.depth_fraction);
        glUniform1f(gl::uniform(*p, "u_max_bend"), desc.bend.max_bend);
        glUniform1f(gl::uniform(*p, "u_tremble"), desc.bend.tremble);
        glUniform1f(gl::uniform(*p, "u_max_inward"), kMaxInwardBend);
    }
    glUseProgram(0);
    return true;
}

void FurPass::prepare(const FrameView& view) {
    if (!desc_.enabled) {
        main_.count = 0;
        return;
    }
    fill_instances(view, nullptr, &main_);
}

void FurPass::fill_instances(const FrameView& view, const glm::mat4* light_vp, InstanceList* out) {
    const bool shadow = light_vp != nullptr;
    const Frustum frustum = Frustum::from_matrix(shadow ? *light_vp : view.projection * view.view);
    const float focal = view.projection[1][1] * 0.5f * float(view.height);
    // Bound of a furry tribble: core + fur + the longest bend.
    const float bound = desc_.shape.core_fraction + desc_.shape.depth_fraction * (1 + desc_.bend.max_bend);
    const glm::vec3 forward(-view.view[0][2], -view.view[1][2], -view.view[2][2]);

    // Room for every tribble at the most shells once, so no frame allocates
    // when the camera comes close or the crowd comes into view.
    const std::size_t most = view.bodies.size() * std::size_t(shell_instances(desc_.lod.max_shells)) * kFloatsPerInstance;
    if (out->data.capacity() < most) out->data.reserve(most);
    if (visible_.capacity() < view.bodies.size()) visible_.reserve(view.bodies.size());
    visible_.clear();
    for (int i = 0; i < int(view.bodies.size()); ++i) {
        const BodyInstance& b = view.bodies[std::size_t(i)];
        if ((shadow || desc_.cull) && !frustum.intersects_sphere(b.position, b.radius * bound)) continue;
        const float depth = glm::dot(b.position - view.eye, forward);
        const float distance = std::max(glm::distance(b.position, view.eye) - b.radius * bound, 1e-3f);
        float shells = fur_shell_count(b.radius * desc_.shape.depth_fraction, distance, focal, desc_.lod);
        if (shadow) shells = std::min(shells, desc_.shadow_shells);
        visible_.push_back({depth, i, shells});
    }
    // Back to front, so nearer fur blends over farther fur.
    std::sort(visible_.begin(), visible_.end(), [](const Visible& a, const Visible& b) { return a.depth > b.depth; });

    out->data.clear();
    out->count = 0;
    for (const Visible& v : visible_) {
        const BodyInstance& b = view.bodies[std::size_t(v.body)];
        const glm::vec3 bend = fur_bend(view.gravity, b.velocity_mean, b.orientation, desc_.bend);
        const float exponent = desc_.reference_shells / v.shells;
        const int n = shell_instances(v.shells);
        for (int s = 0; s < n; ++s) { // inner to outer
            const float data[kFloatsPerInstance] = {
                b.position.x, b.position.y, b.position.z, b.radius,
                b.orientation.x, b.orientation.y, b.orientation.z, b.orientation.w,
                bend.x, bend.y, bend.z, shell_height(s, v.shells),
                b.color.r, b.color.g, b.color.b, shell_fade(s, v.shells),
                exponent, float(b.id % 1024u), 1.0f / v.shells, 0};
            out->data.insert(out->data.end(), data, data + kFloatsPerInstance);
        }
        out->count += n;
    }
}

void FurPass::draw_instances(const gl::Program& program, const InstanceList& list, RenderCounters* counters) {
    glUseProgram(program.get());
    glActiveTexture(GL_TEXTURE0 + kHairUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, hair_.get());
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list.data.size() * sizeof(float)), list.data.data(), GL_STREAM_DRAW);
    glBindVertexArray(shell_.vao.get());
    if (desc_.instanced) {
        glDrawElementsInstanced(GL_TRIANGLES, shell_.index_count, GL_UNSIGNED_INT, nullptr, list.count);
        counters->draw_calls += 1;
    } else {
        // The 2007 way: one draw call per shell (re-pointing the instance
        // attributes at each shell's record).
        for (int i = 0; i < list.count; ++i) {
            for (GLuint a = 0; a < 5; ++a)
                glVertexAttribPointer(gl::attrib::kFirstInstance + a, 4, GL_FLOAT, GL_FALSE,
                                      kFloatsPerInstance * sizeof(float),
                                      reinterpret_cast<void*>((std::size_t(i) * kFloatsPerInstance + a * 4) * sizeof(float)));
            glDrawElementsInstanced(GL_TRIANGLES, shell_.index_count, GL_UNSIGNED_INT, nullptr, 1);
        }
        for (GLuint a = 0; a < 5; ++a)
            glVertexAttribPointer(gl::attrib::kFirstInstance + a, 4, GL_FLOAT, GL_FALSE,
                                  kFloatsPerInstance * sizeof(float), reinterpret_cast<void*>(a * 4 * sizeof(float)));
        counters->draw_calls += list.count;
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void FurPass::draw(RenderCounters* counters) {
    counters->shells_drawn += main_.count;
    if (main_.count == 0) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE); // shells blend; they never hide each other by depth
    glEnable(GL_BLEND);
    // Colour blends; destination alpha stays 1 (the frame is opaque).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    draw_instances(program_, main_, counters);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

void FurPass::draw_depth(const FrameView& view, const glm::mat4& light_view_projection, RenderCounters* counters) {
    // Tribbles outside the light's frustum cast nothing onto what is seen;
    // the shell count is the main pass's, capped at the shadow budget.
    if (!desc_.enabled) return;
    fill_instances(view, &light_view_projection, &shadow_);
    if (shadow_.count > 0) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        // Only the side facing the light: the far side of a closed shell lies
        // in the core's own shadow, and drawing it doubled the pass's cost.
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glUseProgram(depth_program_.get());
        glUniformMatrix4fv(gl::uniform(depth_program_, "u_caster_view_projection"), 1, GL_FALSE, &light_view_projection[0][0]);
        draw_instances(depth_program_, shadow_, counters);
    }
}

} // namespace tribbles
