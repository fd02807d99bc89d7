#include "core/frustum.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace tribbles {

Frustum Frustum::from_matrix(const glm::mat4& m) {
    const glm::mat4 t = glm::transpose(m); // rows of m as columns
    Frustum f;
    f.planes = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[3] + t[2], t[3] - t[2]};
    for (glm::vec4& p : f.planes) p /= glm::length(glm::vec3(p));
    return f;
}

bool Frustum::intersects_sphere(const glm::vec3& c, float r) const {
    for (const glm::vec4& p : planes)
        if (glm::dot(glm::vec3(p), c) + p.w < -r) return false;
    return true;
}

} // namespace tribbles
