#include "light/light_basis.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace tribbles {

LightBasis light_basis(const glm::vec3& direction_to_light) {
    glm::vec3 d = direction_to_light;
    const float length = glm::length(d);
    if (!std::isfinite(length) || length < 1e-12f) d = glm::vec3(0, 1, 0);
    else d /= length;

    // Rodrigues for the rotation taking a = +y to d: with v = a x d and
    // c = a . d, R = I + [v]x + [v]x^2 / (1 + c). 1 + c >= 1 above the horizon;
    // only straight down (c = -1) has no unique minimal rotation, so there a
    // half turn about x stands in (continuity there is not needed).
    const float c = d.y;
    if (c < -0.999999f) return {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
    const glm::vec3 v(d.z, 0.0f, -d.x);
    const float k = 1.0f / (1.0f + c);
    const auto rotate = [&](const glm::vec3& p) { return p + glm::cross(v, p) + glm::cross(v, glm::cross(v, p)) * k; };
    LightBasis b;
    b.right = glm::normalize(rotate({1, 0, 0}));
    b.up = glm::normalize(rotate({0, 0, -1}));
    b.toward = d;
    // Re-orthogonalise against rounding so the shadow camera stays rigid.
    b.up = glm::normalize(b.up - b.toward * glm::dot(b.up, b.toward));
    b.right = glm::cross(b.up, b.toward);
    return b;
}

glm::mat4 light_view_matrix(const LightBasis& b) {
    glm::mat4 m(1.0f);
    for (int i = 0; i < 3; ++i) {
        m[i][0] = b.right[i];
        m[i][1] = b.up[i];
        m[i][2] = b.toward[i];
    }
    return m;
}

} // namespace tribbles
