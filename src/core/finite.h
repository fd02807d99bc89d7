// Whether every component of a vector or matrix is a finite number: the
// guard in front of anything that must survive NaN or infinite input.
#pragma once
#include <cmath>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tribbles {

inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

} // namespace tribbles
