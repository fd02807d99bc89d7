// Where the tribbles start: one sphere per cell of a grid of cubes as wide as
// the largest tribble, filled layer by layer from the floor in a seeded random
// order, each sphere jittered inside its own cell. Spheres in different cells
// cannot overlap, so no rejection sampling and no surprises at 5000 tribbles.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "physics/physics_config.h"
#include "scene/room.h"

namespace tribbles {

struct SpawnedTribble {
    glm::dvec3 position;
    double radius;
    glm::vec3 color; // linear RGB, warm fur tones
};

struct SpawnLayout {
    std::vector<SpawnedTribble> tribbles;
    double top = 0; // highest point of any tribble: a lid below it must be raised
};

// keep_clear: spheres no cell may touch (where the special tribble starts,
// the space in front of the camera).
SpawnLayout spawn_tribbles(std::uint64_t seed, int count, const Room& room, const TribbleMaterial& material,
                           const std::vector<KeepClear>& keep_clear = {});

} // namespace tribbles
