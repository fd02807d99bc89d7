#include "render/room_pass.h"

#include <glm/gtc/type_ptr.hpp>

#include "material/sine_relief.h"
#include "render/frame_uniforms.h"

namespace tribbles {

// Texture coordinates per metre: one relief_ tile per metre of floor.
constexpr float kUvPerMetre = 1.0f;
// Texels per relief_ period: 2 mm on the floor, enough for the bevels to stay
// crisp at the closest the camera gets.
constexpr int kReliefSize = 512;
constexpr GLint kReliefUnit = 0;

bool RoomPass::init(const RoomPassDesc& desc, std::string* error) {
    program_ = gl::build_program({desc.shader_dir, "room", desc.receiver_defines}, error);
    if (!program_) return false;
    FrameUniforms::attach(program_);
    glUseProgram(program_.get());
    glUniform1i(gl::uniform(program_, "u_relief"), kReliefUnit);
    glUseProgram(0);
    depth_program_ = gl::build_program({desc.shader_dir, "shadow_room", {}}, error);
    if (!depth_program_) return false;
    depth_matrix_ = gl::uniform(depth_program_, "u_caster_view_projection");

    MeshData data;
    const std::vector<Box> boxes = desc.room->boxes();
    for (const Box& b : boxes) {
        append_box(data, b, kUvPerMetre);
        if (&b == &boxes.front()) wall_first_index_ = GLsizei(data.indices.size());
    }
    mesh_ = gl::upload_mesh(data, "room");

    const Image image = make_sine_relief_image(SineRelief{}, kReliefSize);
    relief_ = gl::make_texture(GL_TEXTURE_2D, "room relief (sine normal map)");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
    gl::finish_mipmapped_texture(GL_TEXTURE_2D, GL_REPEAT);
    return true;
}

void RoomPass::draw(const gl::PassState& target, RenderCounters* counters) const {
    gl::apply(target);
    glUseProgram(program_.get());
    glActiveTexture(GL_TEXTURE0 + kReliefUnit);
    glBindTexture(GL_TEXTURE_2D, relief_.get());
    glBindVertexArray(mesh_.vao.get());
    glDrawElements(GL_TRIANGLES, mesh_.index_count, GL_UNSIGNED_INT, nullptr);
    counters->draw_calls += 1;
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void RoomPass::draw_depth(const gl::PassState& target, const glm::mat4& light_view_projection,
                          RenderCounters* counters) const {
    // The walls' faces toward the light: a wall is a thick solid, so a
    // receiver behind it, right down to the joints with the floor and the
    // next wall, lies a wall's thickness behind the stored depth (no leaks).
    // The floor slab is left out: it has nothing below it to shade, and from
    // above it would fill the whole map.
    gl::apply(target);
    glUseProgram(depth_program_.get());
    glUniformMatrix4fv(depth_matrix_, 1, GL_FALSE, glm::value_ptr(light_view_projection));
    glBindVertexArray(mesh_.vao.get());
    glDrawElements(GL_TRIANGLES, mesh_.index_count - wall_first_index_, GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(std::size_t(wall_first_index_) * sizeof(std::uint32_t)));
    counters->draw_calls += 1;
    glBindVertexArray(0);
}

} // namespace tribbles
