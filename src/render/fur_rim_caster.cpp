#include "render/fur_rim_caster.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "render/instance_records.h"
#include "scene/mesh_data.h"

namespace tribbles {
namespace {

// Segments of the ring: its outer polygon holds the circle within
// 1 - cos(pi / 48) = 0.2% of the radius, so few fragments are wasted.
constexpr int kRingSegments = 48;

// The unit ring: xy on the circle, z 0 at the inner edge and 1 at the outer.
MeshData make_ring() {
    MeshData m;
    for (int i = 0; i < kRingSegments; ++i) {
        const float a = 6.2831853f * float(i) / float(kRingSegments);
        for (float z : {0.0f, 1.0f}) m.vertices.push_back({glm::vec3(std::cos(a), std::sin(a), z), {}, {}, {}});
    }
    for (std::uint32_t i = 0; i < std::uint32_t(kRingSegments); ++i) {
        const std::uint32_t j = (i + 1) % std::uint32_t(kRingSegments);
        m.indices.insert(m.indices.end(), {2 * i, 2 * j, 2 * i + 1, 2 * i + 1, 2 * j, 2 * j + 1});
    }
    return m;
}

} // namespace

bool FurRimCaster::init(const std::string& shader_dir, GLuint instances, std::string* error) {
    program_ = gl::build_program({shader_dir, "shadow_fur_rim", {}}, error);
    if (!program_) return false;
    ring_ = gl::upload_mesh(make_ring(), "fur shadow rim");
    glBindVertexArray(ring_.vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, instances);
    gl::enable_instance_attributes(instance_layout::kFurLayout);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glUseProgram(program_.get());
    glUniform1f(gl::uniform(program_, "u_ring_outer"), 1.0f / std::cos(3.1415927f / float(kRingSegments)));
    glUseProgram(0);
    return true;
}

void FurRimCaster::draw(const gl::PassState& caster, const glm::mat4& light_view_projection, float solid_height,
                        float solid_sag_texels, int count) {
    // A map texel in metres: the orthographic projection maps its window's
    // width to 2 in clip space.
    const float texel = 2.0f / (glm::length(glm::vec3(light_view_projection[0][0], light_view_projection[1][0],
                                                       light_view_projection[2][0])) *
                                float(caster.viewport[2]));
    gl::PassState s = caster;
    s.cull = gl::Cull::Off; // a flat ring: either winding, as the light's basis turns it
    gl::apply(s);
    glUseProgram(program_.get());
    glUniformMatrix4fv(gl::uniform(program_, "u_caster_view_projection"), 1, GL_FALSE, &light_view_projection[0][0]);
    glUniform1f(gl::uniform(program_, "u_solid_height"), solid_height);
    glUniform1f(gl::uniform(program_, "u_solid_sag"), (solid_sag_texels + 1.0f) * texel);
    glBindVertexArray(ring_.vao.get());
    glDrawElementsInstanced(GL_TRIANGLES, ring_.index_count, GL_UNSIGNED_INT, nullptr, count);
    glBindVertexArray(0);
    gl::apply(caster);
}

} // namespace tribbles
