#include "render/fur_march.h"

namespace tribbles {
namespace {
constexpr GLuint kHairUnit = 0;       // the hair layout, where render/fur_pass.cpp binds it
constexpr GLuint kSceneDepthUnit = 1;
} // namespace

bool FurMarch::init(const std::string& shader_dir, std::vector<std::string> defines, const FurTunables& fur,
                    std::string* error) {
    // Compiled in or out: llvmpipe runs both sides of a branch.
    if (fur.march == 2) defines.push_back("FUR_MARCH_EXACT 1");
    if (fur.march == 1 && fur.march_pixel_light) defines.push_back("FUR_MARCH_PIXEL_LIGHT 1");
    if (fur.march == 1 && fur.march_pixel_tremble) defines.push_back("FUR_MARCH_PIXEL_TREMBLE 1");
    if (fur.march_fast_tremble) defines.push_back("FUR_MARCH_FAST_TREMBLE 1");
    if (!fur.march_skips) defines.push_back("FUR_MARCH_NO_SKIPS 1");
    if (fur.march == 1 && fur.march_screen_lod) defines.push_back("FUR_MARCH_SCREEN_LOD 1");
    program_ = gl::build_program({shader_dir, "fur_march", defines}, error);
    if (!program_) return false;
    if (fur.march_skips) {
        defines.push_back("FUR_STILL 1");
        still_ = gl::build_program({shader_dir, "fur_march", defines}, error);
        if (!still_) return false;
    }
    instances_ = gl::make_buffer(GL_ARRAY_BUFFER, "fur march instances");
    vao_ = gl::make_vertex_array("fur march proxies");
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    gl::enable_instance_attributes(instance_layout::kFurLayout);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    for (const gl::Program* p : programs()) {
        if (!p) continue;
        glUseProgram(p->get());
        glUniform1i(gl::uniform(*p, "u_scene_depth"), kSceneDepthUnit);
    }
    glUseProgram(0);
    return true;
}

void FurMarch::draw(const std::vector<FurInstanceRecord>& tribbles, float beat, const gl::PassState& state,
                    GLuint hair_layout, GLuint scene_depth, RenderCounters* counters) {
    if (!program_ || tribbles.empty()) return;
    gl::PassState s = state;
    s.cull = gl::Cull::Off; // a proxy faces the eye; its strip winds both ways
    gl::apply(s);
    glUseProgram(beat == 0.0f && still_ ? still_.get() : program_.get());
    glActiveTexture(GL_TEXTURE0 + kHairUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, hair_layout);
    glActiveTexture(GL_TEXTURE0 + kSceneDepthUnit);
    glBindTexture(GL_TEXTURE_2D, scene_depth);
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tribbles.size() * sizeof(FurInstanceRecord)), tribbles.data(),
                 GL_STREAM_DRAW);
    glBindVertexArray(vao_.get());
    gl::point_instance_attributes(instance_layout::kFurLayout, 0);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 8, GLsizei(tribbles.size())); // octagons (fur_march.vert)
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
}

} // namespace tribbles
