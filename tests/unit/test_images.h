// Small opaque RGBA images the image-metric tests compare.
#pragma once
#include <cstdint>

#include "core/image.h"
#include "core/rng.h"

namespace tribbles::test {

// Every colour channel `v`, alpha 255.
inline Image flat_image(int w, int h, std::uint8_t v) {
    Image img(w, h);
    for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i % 4 == 3) ? 255 : v;
    return img;
}

// Every colour channel drawn uniformly from 0..255 by Rng(seed), alpha 255.
inline Image noise_image(int w, int h, std::uint64_t seed) {
    Image img(w, h);
    Rng rng(seed);
    for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i % 4 == 3) ? 255 : std::uint8_t(rng.below(256));
    return img;
}

} // namespace tribbles::test
