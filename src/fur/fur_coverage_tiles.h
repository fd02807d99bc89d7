// Where the reduced coat (render/fur_target.h) has anything to composite: a
// full-resolution pixel blends the four low-resolution texels its bilinear
// taps read, so it changes only where one of them has coverage. On the
// flight the tribbles' rectangles are two thirds empty; read back after the
// draw, the coverage trims them to tiles that reach some, and the composite
// shades only those.
#pragma once
#include <cstdint>
#include <vector>

#include "fur/fur_screen_tiles.h"

namespace tribbles {

// Reused frame to frame: no allocation once its storage has grown.
class CoverageTiles {
public:
    // The low-resolution coverage: `rgba` (low_width x low_height texels,
    // 4 bytes each, bottom row first as GL reads them; alpha the coverage)
    // upsampled to a full_width x full_height viewport.
    void build(const std::uint8_t* rgba, int low_width, int low_height, int full_width, int full_height);
    // Whether a pixel of `r` (full resolution) taps a covered texel.
    bool reaches(const PixelRect& r) const;
    // The parts of `rects` (disjoint) that reach coverage, in tiles of
    // `tile` pixels from each rectangle's corner, clipped to it, into *out
    // (disjoint; a tile row's runs merged with the same run in the row above).
    void parts(const std::vector<PixelRect>& rects, int tile, std::vector<PixelRect>* out);

private:
    // The low-resolution texels the bilinear taps of pixels [first, last]
    // read along one axis of `ratio` full-resolution pixels per texel.
    static void taps(int first, int last, float ratio, int size, int* lo, int* hi);
    int width_ = 0, height_ = 0;     // low resolution
    float ratio_x_ = 1, ratio_y_ = 1; // full-resolution pixels per texel
    std::vector<std::uint32_t> sums_; // covered texels below and left of each corner, (width + 1) x (height + 1)
    RunRects runs_;
};

} // namespace tribbles
