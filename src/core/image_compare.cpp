#include "core/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace tribbles {

ImageDifference compare_images(const Image& a, const Image& b, int threshold) {
    ImageDifference r;
    r.diff = Image(a.width, a.height);
    double squared = 0;
    std::size_t off = 0;
    const std::size_t n = std::size_t(a.width) * a.height;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* pa = &a.rgba[i * 4];
        const std::uint8_t* pb = &b.rgba[i * 4];
        std::uint8_t* pd = &r.diff.rgba[i * 4];
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(pa[c]) - int(pb[c]));
            squared += double(d) * d;
            worst = std::max(worst, d);
            pd[c] = std::uint8_t(std::min(255, pa[c] / 4 + d * 4));
        }
        pd[3] = 255;
        r.max_channel_error = std::max(r.max_channel_error, double(worst));
        if (worst > threshold) ++off;
    }
    const double mse = n ? squared / double(n * 3) : 0;
    r.psnr_db = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    r.fraction_off = n ? double(off) / double(n) : 0;
    return r;
}

} // namespace tribbles
