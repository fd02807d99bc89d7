// The colour of a tribble's coat and of each hair in it. Every tribble wears
// one of a few natural coats around its spawn brown, chosen by its id; the
// pale special tribble keeps its colour. Each hair turns its coat's hue and
// saturation a little by seeded values the hair layout stores per hair (the
// same texel on every shell), so a strand keeps one colour from root to tip.
// shaders/fur_shading.glsl (hair_albedo) does the per-hair part on the GPU;
// this is its reference.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace tribbles {

struct CoatPalette {
    const char* name;
    float hue_degrees; // turn of the spawn colour's hue (+: toward yellow)
    float saturation;  // scale of its distance from grey
    float value;       // scale of its brightness
};

// Largest change of a hair's saturation from its coat's, either way.
constexpr float kHairSaturationSpread = 0.4f;

const std::vector<CoatPalette>& coat_palettes();
// A coat at least this light in every channel is the pale one: kept as it is.
bool is_pale_coat(const glm::vec3& linear_rgb);
// Which palette tribble `id` wears (the same id always gets the same).
int coat_palette_index(std::uint32_t id);
// The coat of tribble `id` spawned with `spawn` (linear RGB).
glm::vec3 coat_color(std::uint32_t id, const glm::vec3& spawn);

// `c` turned about the grey axis by `radians` and its distance from grey
// scaled by `saturation`.
glm::vec3 turn_hue(const glm::vec3& c, float radians, float saturation);
// A hair's albedo: its coat, its shade variation and hue seed (the hair
// layout's b and a channels, 0.5 = none), at shell height `height`.
glm::vec3 hair_albedo(const glm::vec3& coat, float variation, float hue_seed, float height, float max_hue_radians);

} // namespace tribbles
