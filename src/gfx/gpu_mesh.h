// A MeshData uploaded to the GPU: one vertex array with the shared Vertex
// layout at attribute locations 0..3 (position, normal, tangent, uv).
// Passes that instance a mesh add their per-instance attributes from 4 up.
#pragma once
#include "gfx/gl_handles.h"
#include "scene/mesh_data.h"

namespace tribbles::gl {

namespace attrib {
constexpr GLuint kPosition = 0, kNormal = 1, kTangent = 2, kUv = 3, kFirstInstance = 4;
}

struct GpuMesh {
    VertexArray vao;
    Buffer vertices, indices;
    GLsizei index_count = 0;
};

GpuMesh upload_mesh(const MeshData& mesh, const char* label);

} // namespace tribbles::gl
