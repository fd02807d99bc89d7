#include "render/fin_pass.h"

#include "fur/fin_mesh.h"
#include "fur/fin_texture.h"
#include "fur/hair_layout.h"
#include "fur/shell_mesh_lod.h"

namespace tribbles {
namespace {

constexpr GLuint kHairUnit = 0;     // the hair layout, where render/fur_pass.cpp binds it
constexpr GLuint kSideViewUnit = 1;
constexpr int kSideViewHeight = 32; // texels from root to tip
constexpr float kTipAlpha = 0.4f;   // shaders/fur_hair.glsl's
// Fins whose edge's surface normal is closer to the view than this cosine
// are not drawn: only the few rings of edges around a silhouette are.
constexpr float kSilhouetteCosine = 0.35f;

} // namespace

bool FinPass::init(const FinPassDesc& desc, std::string* error) {
    // Fins stand on the finest shells' edges, so they follow the silhouette
    // of a near tribble's shells.
    const int subdivisions = kShellMeshLevels[0];
    program_ = gl::build_program({desc.shader_dir, "fur_fin", desc.defines}, error);
    if (!program_) return false;
    mesh_ = gl::upload_mesh(make_fin_mesh(subdivisions), "fur fins");
    instances_ = gl::make_buffer(GL_ARRAY_BUFFER, "fin instances");
    glBindVertexArray(mesh_.vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    gl::enable_instance_attributes(instance_layout::kFurLayout);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    const FinTexture side = make_fin_texture(*desc.layout, subdivisions, kSideViewHeight, kTipAlpha);
    side_view_ = gl::make_texture(GL_TEXTURE_2D_ARRAY, "fin side view");
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, side.width, side.height, side.layers, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 side.texels.data());
    gl::finish_mipmapped_texture(GL_TEXTURE_2D_ARRAY, GL_CLAMP_TO_EDGE);

    glUseProgram(program_.get());
    glUniform1i(gl::uniform(program_, "u_fins"), kSideViewUnit);
    glUniform1i(gl::uniform(program_, "u_face_vertices"), fin_face_vertices(subdivisions));
    glUniform1i(gl::uniform(program_, "u_subdivisions"), subdivisions);
    glUniform1f(gl::uniform(program_, "u_fin_strength"), desc.strength);
    glUniform1f(gl::uniform(program_, "u_silhouette_cosine"), kSilhouetteCosine);
    glUseProgram(0);
    return true;
}

void FinPass::draw(const std::vector<FurInstanceRecord>& shells, const gl::PassState& shell_state, GLuint hair_layout,
                   RenderCounters* counters) {
    if (!program_) return;
    tribbles_.clear();
    for (std::size_t i = 0; i < shells.size(); ++i)
        if (i == 0 || shells[i].position_radius != shells[i - 1].position_radius) tribbles_.push_back(shells[i]);
    if (tribbles_.empty()) return;
    gl::PassState s = shell_state;
    s.cull = gl::Cull::Off; // a fin is seen from either side
    gl::apply(s);
    glUseProgram(program_.get());
    glActiveTexture(GL_TEXTURE0 + kHairUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, hair_layout);
    glActiveTexture(GL_TEXTURE0 + kSideViewUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, side_view_.get());
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tribbles_.size() * sizeof(FurInstanceRecord)), tribbles_.data(),
                 GL_STREAM_DRAW);
    glBindVertexArray(mesh_.vao.get());
    gl::point_instance_attributes(instance_layout::kFurLayout, 0);
    glDrawElementsInstanced(GL_TRIANGLES, mesh_.index_count, GL_UNSIGNED_INT, nullptr, GLsizei(tribbles_.size()));
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glActiveTexture(GL_TEXTURE0);
}

} // namespace tribbles
