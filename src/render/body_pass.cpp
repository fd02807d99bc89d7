#include "render/body_pass.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/frustum.h"
#include "fur/shell_mesh_lod.h"
#include "render/frame_uniforms.h"

namespace tribbles {

int core_mesh_level(float radius_px) {
    int level = 0;
    for (int i = 1; i < kCoreMeshLevelCount; ++i)
        if (cube_sphere_sag(kCoreMeshLevels[i]) * radius_px <= kCoreMeshErrorPx) level = i;
    return level;
}
// The sphere drawn into the shadow map: 6 (432 triangles) is within 0.9% of
// the radius everywhere (3.4 mm on a 0.4 m body, under a shadow texel) and
// lies inside the true sphere, so a body's lit side never meets its own
// caster. Vertex work is what bodies cost llvmpipe, so this matters.
constexpr int kShadowSphereSubdivisions = 6;

bool BodyPass::init(const BodyPassDesc& desc, std::string* error) {
    desc_ = desc;
    std::vector<std::string> defines = desc.receiver_defines;
    if (desc.under_coat) defines.push_back("BODY_UNDER_FUR_COAT 1");
    program_ = gl::build_program({desc.shader_dir, "body", defines}, error);
    if (!program_) return false;
    FrameUniforms::attach(program_);
    depth_program_ = gl::build_program({desc.shader_dir, "shadow_body", {}}, error);
    if (!depth_program_) return false;
    depth_matrix_ = gl::uniform(depth_program_, "u_caster_view_projection");
    instances_ = gl::make_buffer(GL_ARRAY_BUFFER, "body instances");
    for (int level = 0; level < kCoreMeshLevelCount; ++level)
        spheres_[level] = gl::upload_mesh(make_cube_sphere(kCoreMeshLevels[level]), "body sphere");
    shadow_sphere_ = gl::upload_mesh(make_cube_sphere(kShadowSphereSubdivisions), "body shadow sphere");
    for (int m = 0; m <= kCoreMeshLevelCount; ++m) {
        glBindVertexArray((m < kCoreMeshLevelCount ? spheres_[m] : shadow_sphere_).vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
        gl::enable_instance_attributes(instance_layout::kBodyLayout);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

int BodyPass::gather(const FrameView& view, const Frustum& frustum, bool use_frustum, int* culled) {
    staging_.clear();
    for (const BodyInstance& b : view.bodies) {
        if (use_frustum && !frustum.intersects_sphere(b.position, b.radius)) {
            *culled += 1;
            continue;
        }
        const glm::quat& q = b.orientation;
        staging_.push_back({glm::vec4(b.position, b.radius * desc_.radius_scale), glm::vec4(q.x, q.y, q.z, q.w),
                            glm::vec4(b.color, 1.0f)});
    }
    return int(staging_.size());
}

void BodyPass::upload_instances() {
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    // Orphan and refill: the driver hands out fresh storage instead of
    // waiting for the previous draw to finish with the old one.
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging_.size() * sizeof(BodyInstanceRecord)), staging_.data(),
                 GL_STREAM_DRAW);
}

void BodyPass::draw_run(const gl::GpuMesh& mesh, int first, int count, RenderCounters* counters) {
    glBindVertexArray(mesh.vao.get());
    // No base instance in GL 3.3: the attributes start at the run's first record.
    gl::point_instance_attributes(instance_layout::kBodyLayout, std::size_t(first));
    glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
    counters->draw_calls += 1;
    glBindVertexArray(0);
}

void BodyPass::sort_by_mesh_level(const FrameView& view, int* counts) {
    const float focal = view.projection[1][1] * 0.5f * float(view.height);
    // Room for every body in both copies, so a growing crowd in view does
    // not allocate frame after frame.
    for (std::vector<BodyInstanceRecord>* v : {&staging_, &sorted_})
        if (v->capacity() < view.bodies.size()) v->reserve(view.bodies.size());
    if (levels_.capacity() < view.bodies.size()) levels_.reserve(view.bodies.size());
    levels_.clear();
    std::fill(counts, counts + kCoreMeshLevelCount, 0);
    for (const BodyInstanceRecord& r : staging_) {
        const float radius = r.position_radius.w;
        const float distance = std::max(glm::distance(glm::vec3(r.position_radius), view.eye) - radius, 1e-3f);
        levels_.push_back(core_mesh_level(radius * focal / distance));
        ++counts[levels_.back()];
    }
    int next[kCoreMeshLevelCount];
    for (int l = 0, sum = 0; l < kCoreMeshLevelCount; sum += counts[l++]) next[l] = sum;
    sorted_.resize(staging_.size());
    for (std::size_t i = 0; i < staging_.size(); ++i) sorted_[std::size_t(next[levels_[i]]++)] = staging_[i];
    std::swap(staging_, sorted_);
}

void BodyPass::draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters) {
    const int drawn =
        gather(view, Frustum::from_matrix(view.projection * view.view), desc_.cull, &counters->bodies_culled);
    counters->bodies_drawn += drawn;
    if (drawn == 0) return;
    int counts[kCoreMeshLevelCount];
    sort_by_mesh_level(view, counts);
    gl::apply(target);
    glUseProgram(program_.get());
    upload_instances();
    for (int level = 0, first = 0; level < kCoreMeshLevelCount; first += counts[level++])
        if (counts[level] > 0) draw_run(spheres_[level], first, counts[level], counters);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

int BodyPass::draw_depth(const FrameView& view, const gl::PassState& target, const glm::mat4& light_view_projection,
                         RenderCounters* counters, int* culled) {
    // The light's frustum planes: its window holds what the camera sees and
    // its far plane lies behind it, so a body outside cannot shade anything visible.
    const int drawn = gather(view, Frustum::from_matrix(light_view_projection), desc_.cull, culled);
    // Under the coat every core lies inside its fur's solid shadow shell, so
    // seen from the light the shell hides it: its depth would lose the depth
    // test to the coat's everywhere, and it casts through the coat instead.
    if (drawn == 0 || desc_.under_coat) return drawn;
    gl::apply(target);
    glUseProgram(depth_program_.get());
    glUniformMatrix4fv(depth_matrix_, 1, GL_FALSE, glm::value_ptr(light_view_projection));
    upload_instances();
    draw_run(shadow_sphere_, 0, drawn, counters);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return drawn;
}

} // namespace tribbles
