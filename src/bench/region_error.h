// Error where the eye looks: the benchmark's error measured on the pixels of
// a region only (the tribbles the reference shows, the shadows it casts),
// beside the whole-frame figures. A small crowd covers a tenth of the frame,
// so a row that drops the fur entirely still scores a whole-frame SSIM of
// 0.94; on the fur's own pixels it scores about half that.
#pragma once
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/ssim.h"

namespace tribbles {

// A set of pixels of a width x height frame, row 0 at the top.
struct PixelMask {
    int width = 0, height = 0;
    std::vector<std::uint8_t> on; // width * height, nonzero: in the region
    int count() const;
};

// Every pixel within `radius` (Euclidean) of one in `mask`: soft silhouettes
// and a fur's haze spread past the pixels the renderer marked.
PixelMask dilate(const PixelMask& mask, int radius);

// The pixels of a shadow-term image (Renderer's shadow_term output: grey, 1
// lit) whose term is below `below` (0..255) on the red channel.
PixelMask shadow_region(const Image& shadow_term, int below);

struct RegionError {
    int pixels = 0;     // in the region
    double ssim = 1;    // the SSIM map averaged over the region
    double psnr = 0;    // PSNR over the region's RGB; infinite when identical
};

// `map` is ssim_map(reference, image); an empty region gives pixels 0.
RegionError region_error(const Image& reference, const Image& image, const SsimMap& map, const PixelMask& region);

} // namespace tribbles

namespace tribbles {

// One row's error against the reference on one frame: the whole frame and
// the two regions (masks from the reference: fur dilated, shadow term).
struct FrameError {
    double psnr = 0, ssim = 1;  // whole frame; psnr capped at kPsnrCap
    RegionError fur, shadow;    // psnr capped too
};
constexpr double kPsnrCap = 99.0; // what identical images report instead of infinity
FrameError frame_error(const Image& reference, const Image& image, const PixelMask& fur, const PixelMask& shadow);

// A row's frames: per-frame values and their summaries. Regions that a frame
// does not show (no tribble in view) leave that frame out of the region's
// figures; its per-frame entry is 1 (SSIM) or kPsnrCap.
struct ErrorSeries {
    std::vector<double> psnr, ssim, fur_ssim, fur_psnr, shadow_ssim;
    std::vector<int> fur_pixels, shadow_pixels;
    void add(const FrameError& e);
};
struct ErrorSummary {
    double psnr_min = kPsnrCap, psnr_mean = kPsnrCap, ssim_min = 1, ssim_mean = 1;
    double fur_ssim_min = 1, fur_ssim_mean = 1, fur_psnr_min = kPsnrCap, fur_psnr_mean = kPsnrCap;
    double fur_pixels = 0;      // mean per frame, all frames
    double shadow_ssim_mean = 1, shadow_pixels = 0;
};
ErrorSummary summarize_errors(const ErrorSeries& s);

} // namespace tribbles
