// The reduced fur target's nearest depth (render/fur_target.h) worked out on
// the CPU from the scene's depth read back, where that depth cannot be
// sampled (OSMesa's or a window's own framebuffer): on llvmpipe the read is
// a copy, while copying it into a texture is a full-screen blit, and this
// loop is cheaper than the reduce pass that then reads it
// (shaders/fur_target.frag, FUR_REDUCE: the same texels, the same floats).
#pragma once
#include <cstdint>
#include <vector>

#include "fur/fur_screen_tiles.h"

namespace tribbles {

struct PackedDepth {
    const std::uint32_t* texels = nullptr; // GL_UNSIGNED_INT_24_8: depth in the high 24 bits; bottom row first
    int width = 0, height = 0;
};

// The window depth of a 24-bit depth value as GL reads it in a shader.
float unorm24_depth(std::uint32_t packed);

// For each texel of `rect` (in a low_width x low_height target over the
// depth's pixels): the nearest depth of the full-resolution pixels whose
// centres it covers and its view distance under a perspective projection
// (its [2][2] and [3][2]), as two floats into rg (low_width x low_height x 2).
// Reused frame to frame: no allocation once its storage has grown.
class NearestDepthReduce {
public:
    void run(const PackedDepth& depth, int low_width, int low_height, const PixelRect& rect, float projection22,
             float projection32, float* rg);

private:
    std::vector<int> columns_;          // each texel column's full-resolution columns
    std::vector<std::uint32_t> nearest_; // a row's nearest depth bits
};

} // namespace tribbles
