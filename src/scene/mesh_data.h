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
// nearly equal area: no poles to pinch. Faces come in the order +x, -x, +y,
// -y, +z, -z, each with (subdivisions + 1)^2 vertices, so a vertex's face is
// its index / (subdivisions + 1)^2; uv is the position within its face, 0..1.
MeshData make_cube_sphere(int subdivisions);

// The point on the unit cube-sphere at (s, t) in 0..1 of `face` (0..5, order
// as above): the same warp the mesh uses, so textures generated per face line
// up with it.
glm::vec3 cube_sphere_point(int face, float s, float t);

} // namespace tribbles
