#include "render/frame_uniforms.h"

#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "render/shadow_receiver.h"

namespace tribbles {
namespace {

struct alignas(16) FrameBlock { // std140: mat4 = 4 vec4, vec4 = 16 bytes
    glm::mat4 view, projection, view_projection;
    glm::vec4 eye, light_direction, light_color, ambient, time_beat;
};

} // namespace

void FrameUniforms::init() {
    buffer_ = gl::make_buffer(GL_UNIFORM_BUFFER, "frame uniforms");
    glBufferData(GL_UNIFORM_BUFFER, sizeof(FrameBlock), nullptr, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

void FrameUniforms::upload(const FrameView& v) {
    FrameBlock b;
    b.view = v.view;
    b.projection = v.projection;
    b.view_projection = v.projection * v.view;
    b.eye = glm::vec4(v.eye, 1);
    b.light_direction = glm::vec4(v.light_direction, 0);
    b.light_color = glm::vec4(v.light_color, 1);
    b.ambient = glm::vec4(v.ambient_color, 1);
    // Time wraps at an hour so float precision stays sub-millisecond.
    b.time_beat = glm::vec4(float(std::fmod(v.time, 3600.0)), v.beat, 0, 0);
    glBindBuffer(GL_UNIFORM_BUFFER, buffer_.get());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof b, &b);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBinding, buffer_.get());
}

void FrameUniforms::attach(const gl::Program& program) {
    const GLuint index = glGetUniformBlockIndex(program.get(), "Frame");
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program.get(), index, kFrameBinding);
    attach_shadow_receiver(program.get()); // programs that include shadow.glsl
}

} // namespace tribbles
