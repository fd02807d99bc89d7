// Structural similarity (Wang, Bovik, Sheikh, Simoncelli 2004): the mean over
// the image of local luminance, contrast and structure agreement, with the
// paper's 11x11 Gaussian window (sigma 1.5), K1 = 0.01, K2 = 0.03, on luma
// (Rec. 601) in 0..255. Only windows that fit inside the image count (MATLAB's
// 'valid'); images smaller than the window use one window as large as fits.
#pragma once
#include "core/image.h"

namespace tribbles {

// a and b must have equal sizes. 1 for identical images.
double ssim(const Image& a, const Image& b);

} // namespace tribbles
