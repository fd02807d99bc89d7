// The room the tribbles live in: a floor and four walls, open to the sky so
// the travelling light can shine in. The renderer draws the boxes; physics
// collides with the planes of their inner faces (six half-spaces with an
// invisible lid, physics/physics_world.cpp). Units are metres, y is up,
// the floor's top face is y = 0 and the room is centred on the origin.
#pragma once
#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace tribbles {

struct Box {
    glm::vec3 center;
    glm::vec3 half_extents;
};

struct Room {
    float half_width = 6.0f;      // interior half size along x
    float half_depth = 6.0f;      // interior half size along z
    float wall_height = 2.0f;     // low enough for the light to reach the floor
    float wall_thickness = 0.3f;
    float floor_thickness = 0.3f;
    float lid_height = 8.0f;      // invisible ceiling: nothing jumps out

    // Floor first, then the walls at -x, +x, -z, +z.
    std::vector<Box> boxes() const;
    Box floor() const;
    std::array<Box, 4> walls() const; // -x, +x, -z, +z: the room's shadow casters (the floor casts on nothing)
    // True if p lies inside the interior volume (floor to lid), with a margin.
    bool contains(const glm::vec3& p, float margin = 0.0f) const;
};

} // namespace tribbles
