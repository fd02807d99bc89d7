// Triangle meshes on the CPU: a vertex layout shared by every lit surface
// (position, normal, tangent with handedness, texture coordinate) and
// generators for boxes and seamless spheres.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/room.h"

namespace tribbles {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 tangent; // xyz along +u, w = handedness of the bitangent
    glm::vec2 uv;
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise from outside
};

// Six faces; uv in metres (so a texture tiles at a fixed world scale).
void append_box(MeshData& mesh, const Box& box, float uv_per_metre);

// A unit sphere made from a subdivided cube, each face warped so cells have
// nearly equal area: no poles to pinch and no seam where the texture wraps.
// `subdivisions` quads per cube edge (>= 1). uv is unused (zero): surfaces on
// it are textured from object-space position.
MeshData make_cube_sphere(int subdivisions);

} // namespace tribbles
