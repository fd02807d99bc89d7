// View-frustum planes from a view-projection matrix (Gribb & Hartmann), and
// the sphere test used to skip what the camera cannot see.
#pragma once
#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace tribbles {

struct Frustum {
    std::array<glm::vec4, 6> planes; // xyz inward unit normal, w offset

    static Frustum from_matrix(const glm::mat4& view_projection);
    // False only when the sphere lies entirely outside one plane.
    bool intersects_sphere(const glm::vec3& center, float radius) const;
};

} // namespace tribbles
