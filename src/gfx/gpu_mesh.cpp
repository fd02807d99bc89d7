#include "gfx/gpu_mesh.h"

#include <cstddef>
#include <string>

namespace tribbles::gl {

GpuMesh upload_mesh(const MeshData& mesh, const char* label) {
    GpuMesh m;
    const std::string name(label);
    m.vao = make_vertex_array(name.c_str());
    m.vertices = make_buffer(GL_ARRAY_BUFFER, (name + " vertices").c_str());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    m.indices = make_buffer(GL_ELEMENT_ARRAY_BUFFER, (name + " indices").c_str());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    const auto attribute = [](GLuint index, GLint size, std::size_t offset) {
        glEnableVertexAttribArray(index);
        glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offset));
    };
    attribute(attrib::kPosition, 3, offsetof(Vertex, position));
    attribute(attrib::kNormal, 3, offsetof(Vertex, normal));
    attribute(attrib::kTangent, 4, offsetof(Vertex, tangent));
    attribute(attrib::kUv, 2, offsetof(Vertex, uv));
    m.index_count = GLsizei(mesh.indices.size());
    glBindVertexArray(0);
    return m;
}

} // namespace tribbles::gl
