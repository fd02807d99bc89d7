// What one instance carries to the GPU, for the instanced body and fur
// draws: a struct per record and the attribute table that points the
// shaders' inputs at its members (shaders/instance.glsl declares the
// placement both share; body.vert and fur.vert the rest).
#pragma once
#include <cstddef>

#include <glm/vec4.hpp>

#include "gfx/gpu_mesh.h"
#include "gfx/instance_attributes.h"

namespace tribbles {

// body.vert, shadow_body.vert
struct BodyInstanceRecord {
    glm::vec4 position_radius; // world position, drawn radius
    glm::vec4 orientation;     // xyzw quaternion, model to world
    glm::vec4 color;           // linear RGB, 1
};

// fur.vert: one shell of one tribble.
struct FurInstanceRecord {
    glm::vec4 position_radius; // world position, physics radius
    glm::vec4 orientation;     // xyzw quaternion, model to world
    glm::vec4 bend_height;     // xyz bend in fur depths (model space), w shell height 0..1
    glm::vec4 color_fade;      // rgb base colour, a fade-in of this shell
    glm::vec4 alpha;           // x opacity exponent (reference shells / shells), z 1 / shells (y, w unused)
};

namespace instance_layout {

using gl::attrib::kFirstInstance;

inline constexpr gl::InstanceAttribute kBody[] = {
    {kFirstInstance + 0, 4, offsetof(BodyInstanceRecord, position_radius)},
    {kFirstInstance + 1, 4, offsetof(BodyInstanceRecord, orientation)},
    {kFirstInstance + 2, 4, offsetof(BodyInstanceRecord, color)},
};
inline constexpr gl::InstanceAttribute kFur[] = {
    {kFirstInstance + 0, 4, offsetof(FurInstanceRecord, position_radius)},
    {kFirstInstance + 1, 4, offsetof(FurInstanceRecord, orientation)},
    {kFirstInstance + 2, 4, offsetof(FurInstanceRecord, bend_height)},
    {kFirstInstance + 3, 4, offsetof(FurInstanceRecord, color_fade)},
    {kFirstInstance + 4, 4, offsetof(FurInstanceRecord, alpha)},
};

inline constexpr gl::InstanceLayout kBodyLayout{kBody, 3, sizeof(BodyInstanceRecord)};
inline constexpr gl::InstanceLayout kFurLayout{kFur, 5, sizeof(FurInstanceRecord)};

} // namespace instance_layout
} // namespace tribbles
