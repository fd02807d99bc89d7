// The hair layout of a tribble, generated once at start-up from a fixed seed:
// random hair roots scattered uniformly over the unit sphere, each with its own
// length, colour variation and tremble phase. Each hair is a cone (full width
// at the root, a point at its tip), so the fur is a height field S over the
// sphere: at shell height h a point is inside a hair where S > h. It is baked
// into six square layers, one per face of the cube-sphere (same warp as the
// mesh), so every shell samples the same texel for the same hair and hairs
// line up into strands. Distances are measured on the sphere itself, so a
// hair near a cube edge continues across it: no seam, no pole.
//
// The texture stores the moments S and S^2, which mipmapping averages
// correctly: a distant, filtered texel still knows the mean and spread of hair
// heights under it, and the shader estimates the share of hairs taller than
// each shell (like variance shadow maps do for depth).
#pragma once
#include <cstdint>
#include <vector>

namespace tribbles {

struct HairLayoutDesc {
    int size = 256;                 // texels per layer side
    std::uint64_t seed = 0x7121bb1e5; // the same on every start
    float hairs_per_steradian = 9000; // root density on the unit sphere
    float root_radius = 0.008f;     // hair radius at the root, unit-sphere units
    float min_length = 0.35f;       // hair lengths, as a fraction of the fur depth
    float max_length = 1.0f;
};

// Texel channels (RGBA16 unorm), read by shaders/fur.frag:
//   r  S: height of the tallest hair cone here, 0..1 of the fur depth (0: a gap)
//   g  S^2 (its mip average minus r^2 is the spread of heights under a texel)
//   b  that hair's colour variation, 0..1 (0.5 = none)
//   a  that hair's tremble phase, 0..1 of a turn
struct HairLayout {
    int size = 0;
    std::vector<std::uint16_t> texels; // 6 layers * size * size * 4, layer-major
    int hair_count = 0;
    double coverage = 0; // share of texels inside some hair (at the root)
};

HairLayout generate_hair_layout(const HairLayoutDesc& desc);

} // namespace tribbles
