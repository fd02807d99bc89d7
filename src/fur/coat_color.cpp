#include "fur/coat_color.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/trigonometric.hpp>

#include "core/rng.h"

namespace tribbles {

const std::vector<CoatPalette>& coat_palettes() {
    static const std::vector<CoatPalette> palettes = {
        {"brown", 0, 1.0f, 1.0f},       // the seed's brown as spawned
        {"chestnut", -7, 1.15f, 0.85f}, // redder, a little darker
        {"chocolate", -3, 0.9f, 0.6f},
        {"ginger", 5, 1.3f, 1.05f},
        {"fawn", 9, 0.75f, 1.15f},      // yellower and paler
        {"agouti", 0, 0.55f, 0.85f},    // grey-brown
    };
    return palettes;
}

bool is_pale_coat(const glm::vec3& c) { return std::min({c.r, c.g, c.b}) >= 0.7f; }

int coat_palette_index(std::uint32_t id) {
    Rng rng = Rng(0xc0a7).fork(id);
    return int(rng.below(std::uint32_t(coat_palettes().size())));
}

glm::vec3 turn_hue(const glm::vec3& c, float radians, float saturation) {
    const glm::vec3 grey((c.r + c.g + c.b) / 3.0f);
    const glm::vec3 chroma = c - grey;
    // Rodrigues about (1,1,1)/sqrt(3); chroma is perpendicular to it.
    const glm::vec3 across = 0.57735027f * glm::vec3(chroma.b - chroma.g, chroma.r - chroma.b, chroma.g - chroma.r);
    const glm::vec3 turned = chroma * std::cos(radians) + across * std::sin(radians);
    return glm::max(grey + turned * saturation, glm::vec3(0.0f));
}

glm::vec3 coat_color(std::uint32_t id, const glm::vec3& spawn) {
    if (is_pale_coat(spawn)) return spawn;
    const CoatPalette& p = coat_palettes()[std::size_t(coat_palette_index(id))];
    return turn_hue(spawn, glm::radians(p.hue_degrees), p.saturation) * p.value;
}

glm::vec3 hair_albedo(const glm::vec3& coat, float variation, float hue_seed, float height, float max_hue_radians) {
    const float angle = (hue_seed - 0.5f) * 2.0f * max_hue_radians;
    const float saturation = 1.0f - (variation - 0.5f) * 2.0f * kHairSaturationSpread;
    const glm::vec3 c = max_hue_radians > 0 ? turn_hue(coat, angle, saturation) : coat;
    return c * (1.0f + (variation - 0.5f) * 0.6f) * (1.0f + 0.25f * height);
}

} // namespace tribbles
