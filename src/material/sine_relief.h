// The seed's RGB sine texture: a tileable height field built from sines (a
// bevelled, slightly domed tile with two fine crossing ripples), stored as a
// tangent-space normal map in RGB (x along +u, y along +v, z out of the
// surface, each mapped from [-1, 1] to [0, 255]) with the height itself in
// alpha, which shaders/room.frag reads to darken the grooves and to keep
// specular on the raised tiles. One period spans uv [0, 1)^2.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/image.h"

namespace tribbles {

struct SineRelief {
    float depth = 0.015f;   // height of a tile's top over its groove, in uv units (metres on the floor)
    float bevel = 0.06f;    // width of the bevel from groove to top, uv units
    float dome = 0.006f;    // extra height at a tile's middle
    float ripple = 0.002f;  // peak-to-peak height of the fine sine ripples
    int ripple_waves = 6;   // ripple crests per period, along u and along v

    // Height in uv units (0 at the groove) and its gradient d h / d (u, v).
    float height(glm::vec2 uv) const;
    glm::vec2 gradient(glm::vec2 uv) const;
    float max_height() const { return depth + dome + ripple; }
    // Unit tangent-space normal (-dh/du, -dh/dv, 1) normalised.
    glm::vec3 normal(glm::vec2 uv) const;
};

// A size x size RGBA image of the relief: rgb the encoded normal, alpha the
// height scaled to 0..255 over [0, max_height()]. Sampled at texel centres.
Image make_sine_relief_image(const SineRelief& relief, int size);

} // namespace tribbles
