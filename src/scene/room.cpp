#include "scene/room.h"

namespace tribbles {

std::vector<Box> Room::boxes() const {
    const std::array<Box, 4> w = walls();
    return {floor(), w[0], w[1], w[2], w[3]};
}

Box Room::floor() const {
    return {{0, -floor_thickness * 0.5f, 0}, {half_width + wall_thickness, floor_thickness * 0.5f, half_depth + wall_thickness}};
}

std::array<Box, 4> Room::walls() const {
    const float t = wall_thickness, h = wall_height;
    const float outer_z = half_depth + t;
    return {{
        {{-half_width - t * 0.5f, h * 0.5f, 0}, {t * 0.5f, h * 0.5f, outer_z}},
        {{half_width + t * 0.5f, h * 0.5f, 0}, {t * 0.5f, h * 0.5f, outer_z}},
        {{0, h * 0.5f, -half_depth - t * 0.5f}, {half_width, h * 0.5f, t * 0.5f}},
        {{0, h * 0.5f, half_depth + t * 0.5f}, {half_width, h * 0.5f, t * 0.5f}},
    }};
}

bool Room::contains(const glm::vec3& p, float margin) const {
    return p.x >= -half_width - margin && p.x <= half_width + margin && p.z >= -half_depth - margin &&
           p.z <= half_depth + margin && p.y >= -margin && p.y <= lid_height + margin;
}

} // namespace tribbles
