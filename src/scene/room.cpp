#include "scene/room.h"

namespace tribbles {

std::vector<Box> Room::boxes() const {
    const float t = wall_thickness, h = wall_height;
    const float outer_x = half_width + t, outer_z = half_depth + t;
    return {
        {{0, -floor_thickness * 0.5f, 0}, {outer_x, floor_thickness * 0.5f, outer_z}},
        {{-half_width - t * 0.5f, h * 0.5f, 0}, {t * 0.5f, h * 0.5f, outer_z}},
        {{half_width + t * 0.5f, h * 0.5f, 0}, {t * 0.5f, h * 0.5f, outer_z}},
        {{0, h * 0.5f, -half_depth - t * 0.5f}, {half_width, h * 0.5f, t * 0.5f}},
        {{0, h * 0.5f, half_depth + t * 0.5f}, {half_width, h * 0.5f, t * 0.5f}},
    };
}

bool Room::contains(const glm::vec3& p, float margin) const {
    return p.x >= -half_width - margin && p.x <= half_width + margin && p.z >= -half_depth - margin &&
           p.z <= half_depth + margin && p.y >= -margin && p.y <= lid_height + margin;
}

} // namespace tribbles
