#include "bench/region_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tribbles {

int PixelMask::count() const {
    int n = 0;
    for (std::uint8_t v : on) n += v != 0;
    return n;
}

PixelMask dilate(const PixelMask& mask, int radius) {
    PixelMask out{mask.width, mask.height, std::vector<std::uint8_t>(mask.on.size(), 0)};
    // The disc's offsets, once.
    std::vector<std::pair<int, int>> disc;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
            if (dx * dx + dy * dy <= radius * radius) disc.push_back({dx, dy});
    for (int y = 0; y < mask.height; ++y)
        for (int x = 0; x < mask.width; ++x) {
            if (!mask.on[std::size_t(y) * std::size_t(mask.width) + std::size_t(x)]) continue;
            for (const auto& [dx, dy] : disc) {
                const int px = x + dx, py = y + dy;
                if (px >= 0 && py >= 0 && px < mask.width && py < mask.height)
                    out.on[std::size_t(py) * std::size_t(mask.width) + std::size_t(px)] = 1;
            }
        }
    return out;
}

PixelMask shadow_region(const Image& term, int below) {
    PixelMask out{term.width, term.height, std::vector<std::uint8_t>(std::size_t(term.width) * term.height, 0)};
    for (std::size_t i = 0; i < out.on.size(); ++i) out.on[i] = term.rgba[i * 4] < below;
    return out;
}

RegionError region_error(const Image& reference, const Image& image, const SsimMap& map, const PixelMask& region) {
    RegionError e;
    double ssim_sum = 0, squared = 0;
    for (int y = 0; y < region.height; ++y)
        for (int x = 0; x < region.width; ++x) {
            if (!region.on[std::size_t(y) * std::size_t(region.width) + std::size_t(x)]) continue;
            ++e.pixels;
            ssim_sum += map.at_pixel(x, y);
            const std::uint8_t *a = reference.pixel(x, y), *b = image.pixel(x, y);
            for (int c = 0; c < 3; ++c) squared += double(a[c] - b[c]) * double(a[c] - b[c]);
        }
    if (e.pixels == 0) return e;
    e.ssim = ssim_sum / e.pixels;
    const double mse = squared / (3.0 * e.pixels);
    e.psnr = mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    return e;
}

} // namespace tribbles

#include "core/image_compare.h"

namespace tribbles {
namespace {

double capped(double psnr) { return std::isfinite(psnr) ? std::min(psnr, kPsnrCap) : kPsnrCap; }

// Min and mean of v over the frames where `pixels` is nonzero.
void region_stats(const std::vector<double>& v, const std::vector<int>& pixels, double* min, double* mean) {
    double sum = 0, lowest = 0;
    int n = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (pixels[i] == 0) continue;
        lowest = n == 0 ? v[i] : std::min(lowest, v[i]);
        sum += v[i];
        ++n;
    }
    if (n == 0) return;
    if (min) *min = lowest;
    *mean = sum / n;
}

double mean_count(const std::vector<int>& v) {
    double s = 0;
    for (int x : v) s += x;
    return v.empty() ? 0 : s / double(v.size());
}

} // namespace

FrameError frame_error(const Image& reference, const Image& image, const PixelMask& fur, const PixelMask& shadow) {
    FrameError e;
    const SsimMap map = ssim_map(reference, image);
    e.ssim = map.mean();
    e.psnr = capped(compare_images(reference, image, 8).psnr_db);
    e.fur = region_error(reference, image, map, fur);
    e.fur.psnr = capped(e.fur.psnr);
    e.shadow = region_error(reference, image, map, shadow);
    e.shadow.psnr = capped(e.shadow.psnr);
    return e;
}

void ErrorSeries::add(const FrameError& e) {
    psnr.push_back(e.psnr);
    ssim.push_back(e.ssim);
    fur_ssim.push_back(e.fur.ssim);
    fur_psnr.push_back(e.fur.pixels ? e.fur.psnr : kPsnrCap);
    fur_pixels.push_back(e.fur.pixels);
    shadow_ssim.push_back(e.shadow.ssim);
    shadow_pixels.push_back(e.shadow.pixels);
}

ErrorSummary summarize_errors(const ErrorSeries& s) {
    ErrorSummary r;
    const std::vector<int> every(s.psnr.size(), 1);
    region_stats(s.psnr, every, &r.psnr_min, &r.psnr_mean);
    region_stats(s.ssim, every, &r.ssim_min, &r.ssim_mean);
    region_stats(s.fur_ssim, s.fur_pixels, &r.fur_ssim_min, &r.fur_ssim_mean);
    region_stats(s.fur_psnr, s.fur_pixels, &r.fur_psnr_min, &r.fur_psnr_mean);
    region_stats(s.shadow_ssim, s.shadow_pixels, nullptr, &r.shadow_ssim_mean);
    r.fur_pixels = mean_count(s.fur_pixels);
    r.shadow_pixels = mean_count(s.shadow_pixels);
    return r;
}

} // namespace tribbles
