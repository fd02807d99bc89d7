// Which patches of the room a shadow can fall on this frame. Seen along the
// directional light, a caster can darken a receiver only where their outlines
// overlap, widened by how far the shadow lookup's filter reaches. A patch
// that no caster's outline comes near is lit wherever it faces the light, so
// RoomPass draws it without the lookup: the same pixels, fewer texture taps.
// The test is conservative (outlines only, no depth order), never the other way.
#pragma once
#include <array>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/room.h"

namespace tribbles {

// A flat convex quad of the room, corners in order around it.
using RoomPatch = std::array<glm::vec3, 4>;

struct ShadowCasterSphere {
    glm::vec3 center;
    float radius;
};

// This frame's casters as the shadow map holds them.
struct ShadowCasters {
    glm::vec3 light_direction{0, 1, 0};      // unit, from surfaces toward the light
    float reach = 0;                         // metres a shadow's filtered edge reaches past its caster
    std::vector<Box> boxes;                  // static casters (the walls)
    std::vector<ShadowCasterSphere> spheres; // moving ones, each wholly inside its sphere
};

// How far past a caster's outline the shadow lookup can see it (metres): the
// filter box of `pcf` texels and the bilinear tap beyond it, the normal
// offset, and a texel for the map's snapping, at the texel size of the map
// `map_size` texels square over `light_view_projection`'s window.
float shadow_filter_reach(const glm::mat4& light_view_projection, int map_size, int pcf, float normal_bias);

class ShadowReach {
public:
    // Projects the casters along the light for the tests below.
    void begin(const ShadowCasters& casters);
    // Whether a caster other than box `own_box` (the patch's own solid,
    // which cannot shade its outside; -1 for none) may shade `patch`.
    bool may_shade(const RoomPatch& patch, int own_box) const;

private:
    glm::vec2 project(const glm::vec3& p) const;

    glm::vec3 right_{1, 0, 0}, up_{0, 0, 1};
    float reach_ = 0;
    std::vector<std::array<glm::vec2, 8>> boxes_; // corners in the light's plane
    std::vector<std::array<glm::vec2, 3>> box_axes_; // the boxes' edge directions there
    std::vector<glm::vec3> spheres_;               // xy: centre in the light's plane, z: radius
};

} // namespace tribbles
