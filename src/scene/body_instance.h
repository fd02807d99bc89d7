// One tribble as the simulation hands it to the camera and the renderer:
// where it is, how it is turned, what colour it is and how it moves. A plain
// value: physics fills it, the follow camera and the render passes read it.
#pragma once
#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace tribbles {

struct BodyInstance {
    glm::vec3 position;            // world, interpolated between physics steps
    float radius;
    glm::quat orientation;         // model to world
    glm::vec3 color;               // linear RGB
    glm::vec3 velocity_mean{0};    // world m/s, mean of the last 20 velocity samples (bends the fur)
    std::uint32_t id = 0;          // stable per tribble: seeds its hair and colour variation
};

} // namespace tribbles
