// The directional light's orthographic shadow frustum, fitted every frame to
// what can cast onto what can be seen: its window (light-space x, y) bounds
// the receivers the camera sees (the room clipped to the view frustum, plus
// every visible body), its near plane reaches back to the farthest caster
// toward the light, its far plane stops behind the farthest visible receiver.
// Against shimmer the window's size moves in ~9% steps and its corner is
// snapped to whole texels, so while the light stands still a moving camera
// leaves every shadow texel where it was. Casters cull against the frustum's
// planes (Frustum::from_matrix(view_projection)): one outside its window, or
// wholly behind its far plane, cannot shade anything the camera sees; the
// near plane lies beyond every caster, so none is ever cut by it.
#pragma once
#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "light/light_basis.h"

namespace tribbles {

struct Aabb {
    glm::vec3 min, max;
};

struct ShadowFitInput {
    glm::vec3 direction_to_light{0, 1, 0};
    glm::mat4 camera_view_projection{1};
    Aabb room{};                        // floor and walls: static casters and receivers
    const glm::vec4* spheres = nullptr; // bodies (xyz centre, w radius): casters, and receivers where seen
    std::size_t sphere_count = 0;
    float sphere_margin = 0;            // added to every radius (hair beyond the core)
    int map_size = 2048;                // texels per side
};

struct ShadowFrustum {
    bool empty = true;            // the camera sees no receiver: no shadow pass needed
    LightBasis basis{};
    glm::mat4 view{1}, projection{1}, view_projection{1}; // world -> light clip space
    glm::vec2 window_min{0}, window_size{0}; // light-space metres
    glm::vec2 texel_size{0};      // metres per shadow texel along light x and y
    float near_z = 0, far_z = 0;  // light-space z (toward the light) of the near and far planes
};

ShadowFrustum fit_shadow_frustum(const ShadowFitInput& input);

// The window size steps: the smallest 2^(k/8) (k integer) at least `extent`.
float quantize_extent(float extent);

} // namespace tribbles
