#include "render/body_pass.h"

#include <glm/gtc/type_ptr.hpp>

#include "core/frustum.h"
#include "render/frame_uniforms.h"

namespace tribbles {

// Quads per cube edge of the body sphere: 16 keeps silhouettes round at
// close range (3072 triangles per body).
constexpr int kSphereSubdivisions = 16;
// The sphere drawn into the shadow map: 6 (432 triangles) is within 0.9% of
// the radius everywhere (3.4 mm on a 0.4 m body, under a shadow texel) and
// lies inside the true sphere, so a body's lit side never meets its own
// caster. Vertex work is what bodies cost llvmpipe, so this matters.
constexpr int kShadowSphereSubdivisions = 6;

bool BodyPass::init(const BodyPassDesc& desc, std::string* error) {
    desc_ = desc;
    program_ = gl::build_program({desc.shader_dir, "body", desc.receiver_defines}, error);
    if (!program_) return false;
    FrameUniforms::attach(program_);
    depth_program_ = gl::build_program({desc.shader_dir, "shadow_body", {}}, error);
    if (!depth_program_) return false;
    depth_matrix_ = gl::uniform(depth_program_, "u_caster_view_projection");
    instances_ = gl::make_buffer(GL_ARRAY_BUFFER, "body instances");
    sphere_ = gl::upload_mesh(make_cube_sphere(kSphereSubdivisions), "body sphere");
    shadow_sphere_ = gl::upload_mesh(make_cube_sphere(kShadowSphereSubdivisions), "body shadow sphere");
    for (const gl::GpuMesh* mesh : {&sphere_, &shadow_sphere_}) {
        glBindVertexArray(mesh->vao.get());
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

void BodyPass::draw_instances(const gl::GpuMesh& mesh, int count, RenderCounters* counters) {
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    // Orphan and refill: the driver hands out fresh storage instead of
    // waiting for the previous draw to finish with the old one.
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging_.size() * sizeof(BodyInstanceRecord)), staging_.data(),
                 GL_STREAM_DRAW);
    glBindVertexArray(mesh.vao.get());
    glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void BodyPass::draw(const FrameView& view, const gl::PassState& target, RenderCounters* counters) {
    const int drawn =
        gather(view, Frustum::from_matrix(view.projection * view.view), desc_.cull, &counters->bodies_culled);
    counters->bodies_drawn += drawn;
    if (drawn == 0) return;
    gl::apply(target);
    glUseProgram(program_.get());
    draw_instances(sphere_, drawn, counters);
}

int BodyPass::draw_depth(const FrameView& view, const gl::PassState& target, const glm::mat4& light_view_projection,
                         RenderCounters* counters, int* culled) {
    // The light's frustum planes: its window holds what the camera sees and
    // its far plane lies behind it, so a body outside cannot shade anything visible.
    const int drawn = gather(view, Frustum::from_matrix(light_view_projection), desc_.cull, culled);
    if (drawn == 0) return 0;
    gl::apply(target);
    glUseProgram(depth_program_.get());
    glUniformMatrix4fv(depth_matrix_, 1, GL_FALSE, glm::value_ptr(light_view_projection));
    draw_instances(shadow_sphere_, drawn, counters);
    return drawn;
}

} // namespace tribbles
