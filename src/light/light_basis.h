// The shadow camera's orientation from the light direction alone: the
// minimal rotation that carries +y onto the direction. Unlike a look-at with a
// fixed up vector it never degenerates at the zenith (where it is the
// identity) and turns continuously everywhere except straight below, which
// no light above the floor reaches.
#pragma once
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tribbles {

struct LightBasis {
    glm::vec3 right;   // light-space +x (shadow map u)
    glm::vec3 up;      // light-space +y (shadow map v)
    glm::vec3 toward;  // light-space +z: unit vector from surfaces toward the light
};

// Any input gives an orthonormal right-handed basis: a zero, tiny or
// non-finite direction is taken as straight overhead.
LightBasis light_basis(const glm::vec3& direction_to_light);

// World to light space (rotation only): rows right, up, toward. The light
// looks along -toward, like an OpenGL camera looks along -z.
glm::mat4 light_view_matrix(const LightBasis& basis);

} // namespace tribbles
