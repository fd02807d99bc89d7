// Image error measures used by the golden-image tests and the benchmark:
// PSNR over RGB, the share of pixels off by more than a threshold, and a
// diff image that makes the differences visible.
#pragma once
#include "core/image.h"

namespace tribbles {

struct ImageDifference {
    double psnr_db = 0;          // infinity for identical images
    double max_channel_error = 0;  // 0..255
    double fraction_off = 0;     // share of pixels with a channel off by more than the threshold
    Image diff;                  // |a-b| per channel, amplified 4x, on a dark copy of a
};

// a and b must have equal sizes (check before calling).
ImageDifference compare_images(const Image& a, const Image& b, int threshold);

} // namespace tribbles
