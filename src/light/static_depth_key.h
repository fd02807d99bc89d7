// When the shadow map's static casters (the room's walls) can be kept from
// an earlier frame: their depth depends only on the light's view-projection
// (its direction and the fitted window and depth range), the caster biases
// and the map's size, so while all of them are bit-identical the walls'
// depth is too, and only the moving casters need drawing over a copy of it.
#pragma once
#include <cstring>

#include <glm/mat4x4.hpp>

namespace tribbles {

struct StaticDepthKey {
    glm::mat4 light_view_projection{1};
    float slope_bias = 0, constant_bias = 0;
    int map_size = 0;
};

inline bool same_static_depth(const StaticDepthKey& a, const StaticDepthKey& b) {
    return std::memcmp(&a.light_view_projection, &b.light_view_projection, sizeof(glm::mat4)) == 0 &&
           std::memcmp(&a.slope_bias, &b.slope_bias, sizeof(float)) == 0 &&
           std::memcmp(&a.constant_bias, &b.constant_bias, sizeof(float)) == 0 && a.map_size == b.map_size;
}

} // namespace tribbles
