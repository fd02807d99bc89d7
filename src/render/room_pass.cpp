#include "render/room_pass.h"

#include "render/frame_uniforms.h"

namespace tribbles {

// Texture coordinates per metre: the floor pattern repeats every metre.
constexpr float kUvPerMetre = 1.0f;

bool RoomPass::init(const std::string& shader_dir, const Room& room, std::string* error) {
    program = gl::build_program({shader_dir, "room", {}}, error);
    if (!program) return false;
    FrameUniforms::attach(program);
    MeshData data;
    for (const Box& b : room.boxes()) append_box(data, b, kUvPerMetre);
    mesh = gl::upload_mesh(data, "room");
    return true;
}

void RoomPass::draw(RenderCounters* counters) const {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glUseProgram(program.get());
    glBindVertexArray(mesh.vao.get());
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
    counters->draw_calls += 1;
    glBindVertexArray(0);
}

} // namespace tribbles
