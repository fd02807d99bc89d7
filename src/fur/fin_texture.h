// The fins' hair, seen from the side: for every grid line of the fin mesh
// (fur/fin_mesh.h) the hair of the seeded layout (fur/hair_layout.h) that
// grows within half a grid cell of it, on its own face, looked at along the
// surface across the line. So a fin shows the very hairs the shells show
// there, by length, colour and place.
#pragma once
#include <cstdint>
#include <vector>

#include "fur/hair_layout.h"

namespace tribbles {

// Texel channels (RGBA8), read by shaders/fur.frag's fin variant:
//   r  opacity of the hair crossed at this height (1 - the light through it)
//   g  colour variation of the hair nearest the line here (the layout's b)
//   b  its phase (the layout's a), which also turns its hue
struct FinTexture {
    int width = 0;  // texels along a line: the layout's size
    int height = 0; // texels from the core (row 0) to the tips
    int layers = 0; // fin_strip_count(subdivisions)
    std::vector<std::uint8_t> texels; // layers * height * width * 4, layer-major
};

// tip_alpha: a hair's opacity at its tip relative to its root (the shells'
// kTipAlpha in shaders/fur_hair.glsl).
FinTexture make_fin_texture(const HairLayout& layout, int subdivisions, int height, float tip_alpha);

} // namespace tribbles
