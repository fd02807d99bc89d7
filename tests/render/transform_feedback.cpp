#include "transform_feedback.h"

namespace tribbles::test {

std::vector<float> capture_points(const std::vector<float>& data, int floats_per_point,
                                  const std::vector<PointAttribute>& attributes, int captured) {
    const GLsizei count = GLsizei(data.size() / std::size_t(floats_per_point));
    GLuint vao = 0, buffers[2] = {0, 0};
    glGenVertexArrays(1, &vao);
    glGenBuffers(2, buffers);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
    for (const PointAttribute& a : attributes) {
        glEnableVertexAttribArray(a.location);
        glVertexAttribPointer(a.location, a.size, GL_FLOAT, GL_FALSE, GLsizei(floats_per_point * sizeof(float)),
                              reinterpret_cast<void*>(std::size_t(a.offset) * sizeof(float)));
    }
    const GLsizeiptr bytes = GLsizeiptr(count) * captured * GLsizeiptr(sizeof(float));
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, count);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    std::vector<float> out(std::size_t(count) * std::size_t(captured));
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, out.data());
    glBindVertexArray(0);
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &vao);
    return out;
}

} // namespace tribbles::test
