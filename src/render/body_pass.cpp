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
// Per instance: position+radius, orientation quaternion (xyzw), colour.
constexpr int kFloatsPerInstance = 12;

bool BodyPass::init(const std::string& shader_dir, bool cull_enabled, float scale,
                    const std::vector<std::string>& receiver_defines, std::string* error) {
    cull = cull_enabled;
    radius_scale = scale;
    program = gl::build_program({shader_dir, "body", receiver_defines}, error);
    if (!program) return false;
    FrameUniforms::attach(program);
    depth_program = gl::build_program({shader_dir, "shadow_body", {}}, error);
    if (!depth_program) return false;
    depth_matrix = gl::uniform(depth_program, "u_caster_view_projection");
    instances = gl::make_buffer(GL_ARRAY_BUFFER, "body instances");
    sphere = gl::upload_mesh(make_cube_sphere(kSphereSubdivisions), "body sphere");
    shadow_sphere = gl::upload_mesh(make_cube_sphere(kShadowSphereSubdivisions), "body shadow sphere");
    for (const gl::GpuMesh* mesh : {&sphere, &shadow_sphere}) {
        glBindVertexArray(mesh->vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, instances.get());
        for (GLuint i = 0; i < 3; ++i) {
            const GLuint location = gl::attrib::kFirstInstance + i;
            glEnableVertexAttribArray(location);
            glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, kFloatsPerInstance * sizeof(float),
                                  reinterpret_cast<void*>(i * 4 * sizeof(float)));
            glVertexAttribDivisor(location, 1);
        }
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return true;
}

int BodyPass::gather(const FrameView& view, const Frustum& frustum, bool use_frustum, int* culled) {
    staging.clear();
    int drawn = 0;
    for (const BodyInstance& b : view.bodies) {
        if (use_frustum && !frustum.intersects_sphere(b.position, b.radius)) {
            *culled += 1;
            continue;
        }
        const float data[kFloatsPerInstance] = {b.position.x,      b.position.y,      b.position.z,
                                                b.radius * radius_scale, b.orientation.x,   b.orientation.y,
                                                b.orientation.z,   b.orientation.w,   b.color.r,
                                                b.color.g,         b.color.b,         1.0f};
        staging.insert(staging.end(), data, data + kFloatsPerInstance);
        ++drawn;
    }
    return drawn;
}

void BodyPass::draw_instances(const gl::GpuMesh& mesh, int count, RenderCounters* counters) {
    glBindBuffer(GL_ARRAY_BUFFER, instances.get());
    // Orphan and refill: the driver hands out fresh storage instead of
    // waiting for the previous draw to finish with the old one.
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(staging.size() * sizeof(float)), staging.data(), GL_STREAM_DRAW);
    glBindVertexArray(mesh.vao.get());
    glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, count);
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void BodyPass::draw(const FrameView& view, RenderCounters* counters) {
    const int drawn = gather(view, Frustum::from_matrix(view.projection * view.view), cull, &counters->bodies_culled);
    counters->bodies_drawn += drawn;
    if (drawn == 0) return;

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glUseProgram(program.get());
    draw_instances(sphere, drawn, counters);
}

int BodyPass::draw_depth(const FrameView& view, const glm::mat4& light_view_projection, RenderCounters* counters,
                         int* culled) {
    // The light's frustum planes: its window holds what the camera sees and
    // its far plane lies behind it, so a body outside cannot shade anything visible.
    const int drawn = gather(view, Frustum::from_matrix(light_view_projection), cull, culled);
    if (drawn == 0) return 0;
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glUseProgram(depth_program.get());
    glUniformMatrix4fv(depth_matrix, 1, GL_FALSE, glm::value_ptr(light_view_projection));
    draw_instances(shadow_sphere, drawn, counters);
    return drawn;
}

} // namespace tribbles
