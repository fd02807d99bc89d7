#include "render/fur_march.h"

namespace tribbles {
namespace {
constexpr GLuint kHairUnit = 0;       // the hair layout, where render/fur_pass.cpp binds it
constexpr GLuint kSceneDepthUnit = 1;

// Opacity exponent 1: the count matching is the identity (FUR_FULL_COUNT).
bool at_reference_count(const FurInstanceRecord& r) { return r.alpha.x == 1.0f; }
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
    if (!fur.march_radius_root) defines.push_back("FUR_MARCH_NORMALIZED_ROOT 1");
    const int variants = fur.march_skips ? 2 : 1;
    for (int still = 0; still < variants; ++still)
        for (int full = 0; full < variants; ++full) {
            std::vector<std::string> d = defines;
            if (still) d.push_back("FUR_STILL 1");
            if (full) d.push_back("FUR_FULL_COUNT 1");
            programs_[still][full] = gl::build_program({shader_dir, "fur_march", d}, error);
            if (!programs_[still][full]) return false;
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

std::array<const gl::Program*, 4> FurMarch::programs() const {
    std::array<const gl::Program*, 4> all{};
    for (int i = 0; i < 4; ++i)
        if (programs_[i / 2][i % 2]) all[std::size_t(i)] = &programs_[i / 2][i % 2];
    return all;
}

void FurMarch::draw(const std::vector<FurInstanceRecord>& tribbles, float beat, const gl::PassState& state,
                    GLuint hair_layout, GLuint scene_depth, RenderCounters* counters) {
    if (!*this || tribbles.empty()) return;
    gl::PassState s = state;
    s.cull = gl::Cull::Off; // a proxy faces the eye; its strip winds both ways
    gl::apply(s);
    const bool skips = bool(programs_[1][0]);
    const gl::Program* set = programs_[beat == 0.0f && skips ? 1 : 0];
    glActiveTexture(GL_TEXTURE0 + kHairUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, hair_layout);
    glActiveTexture(GL_TEXTURE0 + kSceneDepthUnit);
    glBindTexture(GL_TEXTURE_2D, scene_depth);
    glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tribbles.size() * sizeof(FurInstanceRecord)), tribbles.data(),
                 GL_STREAM_DRAW);
    glBindVertexArray(vao_.get());
    // Runs of the draw order at the reference count or not, one draw each.
    for (std::size_t first = 0, end; first < tribbles.size(); first = end) {
        const bool full = skips && at_reference_count(tribbles[first]);
        end = first + 1;
        while (end < tribbles.size() && (!skips || at_reference_count(tribbles[end]) == full)) ++end;
        glUseProgram(set[full ? 1 : 0].get());
        gl::point_instance_attributes(instance_layout::kFurLayout, first);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 8, GLsizei(end - first)); // octagons (fur_march.vert)
        counters->draw_calls += 1;
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
}

} // namespace tribbles
