// How a tribble's fur bends. World gravity and the mean of the last velocity
// samples are carried into the tribble's model space; together they make one
// bend vector B (in fur depths). A shell vertex at height h (0 root .. 1 tip)
// moves by depth * h^2 * B, so hairs stay rooted and curve more toward their
// tips. The music's beat adds a small tremble. shaders/fur.vert computes
// shell_offset() per vertex; this file is its reference and its test bed.
#pragma once
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "fur/fur_tunables.h"

namespace tribbles {

struct FurBendParams {
    float gravity_sag = 0.35f;         // tip sag along gravity at 1 g, in fur depths
    float motion_bend = 0.9f;          // tip bend against motion at high speed, in fur depths
    float reference_speed = 2.5f;      // m/s where the motion bend reaches tanh(1) = 76% of full
    float max_bend = 1.2f;             // cap on |B|: hairs never lie down flatter than this
    float tremble = FurTunables{}.tremble; // fur.tremble: tip tremble at beat 1, in fur depths
};

// Largest inward (toward the centre) radial part of a vertex's bend: with
// B.n >= -kMaxInward the radius 1 + 2h(B.n) keeps growing with h, so a shell
// never crosses the one inside it.
constexpr float kMaxInwardBend = 0.45f;

// The model-space bend vector B for a tribble. Any input gives a finite,
// capped result: zero, NaN or absurd velocities, any orientation.
glm::vec3 fur_bend(const glm::vec3& gravity_world, const glm::vec3& velocity_mean_world,
                   const glm::quat& model_to_world, const FurBendParams& params);

// The offset (in fur depths) of the shell vertex with unit model-space normal
// n at height h, given B, the beat (0..1) and the demo time; the radial part
// is clamped to kMaxInwardBend. Mirrored by shaders/fur.vert.
glm::vec3 shell_offset(const glm::vec3& n, float h, const glm::vec3& bend, float beat, float time,
                       const FurBendParams& params);

// The smooth tremble direction field on the sphere (tangent to it).
glm::vec3 tremble_direction(const glm::vec3& n, float time);

} // namespace tribbles
