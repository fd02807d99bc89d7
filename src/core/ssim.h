// Structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004): the mean over
// the image of local luminance, contrast and structure agreement, with the
// paper's 11x11 Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, on luma
// (Rec. 601) in 0..255. Only windows that fit inside the image count (MATLAB's
// 'valid'); images smaller than the window use one window as large as fits.
#pragma once
#include <vector>

#include "core/image.h"

namespace tribbles {

// a and b must have equal sizes. 1 for identical images.
double ssim(const Image& a, const Image& b);

// The local SSIM of every window: value(x, y) is the window centred on pixel
// (x, y) (pixels nearer the border than half a window take the nearest
// window), so a region's SSIM is the mean of the map over its pixels.
// ssim() is the mean over all windows.
struct SsimMap {
    int width = 0, height = 0;        // windows
    int offset = 0;                   // pixel of window 0's centre, on both axes
    std::vector<double> windows;      // width * height, row 0 at the top
    double at_pixel(int x, int y) const;
    double mean() const;
};
SsimMap ssim_map(const Image& a, const Image& b);

} // namespace tribbles
