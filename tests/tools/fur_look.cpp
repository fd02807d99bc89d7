// Measures how fur reads in an image (issue 19): on the pixels the fur covers
// (where a render differs from the same render with fur.enabled=0 by more
// than 4/255 in some channel), the luma contrast (standard deviation of
// Y' = 0.2126 R + 0.7152 G + 0.0722 B, display values 0..255) and the hue
// spread between neighbouring fur pixels (RMS of the HSV hue difference of
// horizontally adjacent fur pixels, in degrees, where both are coloured
// enough for hue to mean something: value >= 40/255, chroma >= 12/255).
//   fur_look stats FUR BARE
//   fur_look contrast FUR BARE OTHER OTHER_BARE MIN_RATIO
//        holds when FUR's luma deviation is at least MIN_RATIO times OTHER's
//   fur_look hue FUR BARE MIN_DEGREES
//        holds when the neighbour hue spread is at least MIN_DEGREES
// Exit 0 holds, 1 does not, 2 bad usage, 3 unreadable image or no fur found.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/image.h"

using namespace tribbles;

namespace {

constexpr int kHolds = 0, kFails = 1, kUsage = 2, kUnreadable = 3;
constexpr int kMaskThreshold = 4;

struct FurStats {
    long pixels = 0;
    double luma_mean = 0, luma_sd = 0;
    long hue_pairs = 0;
    double hue_rms_degrees = 0;
};

const std::uint8_t* px(const Image& img, int x, int y) { return &img.rgba[(std::size_t(y) * img.width + x) * 4]; }

bool is_fur(const Image& fur, const Image& bare, int x, int y) {
    const std::uint8_t *a = px(fur, x, y), *b = px(bare, x, y);
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a[c]) - int(b[c])) > kMaskThreshold) return true;
    return false;
}

// HSV hue in degrees, or -1 where the pixel is too dark or grey for one.
double hue_degrees(const std::uint8_t* p) {
    const int r = p[0], g = p[1], b = p[2];
    const int hi = std::max(r, std::max(g, b)), lo = std::min(r, std::min(g, b)), chroma = hi - lo;
    if (hi < 40 || chroma < 12) return -1;
    double h = hi == r ? double(g - b) / chroma : hi == g ? 2.0 + double(b - r) / chroma : 4.0 + double(r - g) / chroma;
    return std::fmod(h * 60.0 + 360.0, 360.0);
}

FurStats measure(const Image& fur, const Image& bare) {
    FurStats s;
    double sum = 0, sum2 = 0, hue2 = 0;
    for (int y = 0; y < fur.height; ++y)
        for (int x = 0; x < fur.width; ++x) {
            if (!is_fur(fur, bare, x, y)) continue;
            const std::uint8_t* p = px(fur, x, y);
            const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            sum += luma, sum2 += luma * luma, ++s.pixels;
            if (x + 1 >= fur.width || !is_fur(fur, bare, x + 1, y)) continue;
            const double a = hue_degrees(p), b = hue_degrees(px(fur, x + 1, y));
            if (a < 0 || b < 0) continue;
            const double d = std::fabs(a - b), wrapped = std::min(d, 360.0 - d);
            hue2 += wrapped * wrapped, ++s.hue_pairs;
        }
    if (s.pixels > 0) {
        s.luma_mean = sum / s.pixels;
        s.luma_sd = std::sqrt(std::max(0.0, sum2 / s.pixels - s.luma_mean * s.luma_mean));
    }
    if (s.hue_pairs > 0) s.hue_rms_degrees = std::sqrt(hue2 / s.hue_pairs);
    return s;
}

// Reads FUR and BARE at argv[i], argv[i+1] and measures; false if unreadable or no fur.
bool load_stats(char** argv, int i, FurStats* out) {
    Image fur, bare;
    std::string error;
    if (!read_png(argv[i], &fur, &error) || !read_png(argv[i + 1], &bare, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    if (fur.width != bare.width || fur.height != bare.height) {
        std::fprintf(stderr, "%s and %s differ in size\n", argv[i], argv[i + 1]);
        return false;
    }
    *out = measure(fur, bare);
    std::printf("%s: fur_pixels=%ld luma_mean=%.2f luma_sd=%.2f hue_pairs=%ld hue_rms_deg=%.2f\n", argv[i], out->pixels,
                out->luma_mean, out->luma_sd, out->hue_pairs, out->hue_rms_degrees);
    if (out->pixels == 0) std::fprintf(stderr, "%s: no fur pixels\n", argv[i]);
    return out->pixels > 0;
}

} // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    FurStats a, b;
    if (cmd == "stats" && argc == 4) return load_stats(argv, 2, &a) ? kHolds : kUnreadable;
    if (cmd == "contrast" && argc == 7) {
        if (!load_stats(argv, 2, &a) || !load_stats(argv, 4, &b)) return kUnreadable;
        const double ratio = b.luma_sd > 0 ? a.luma_sd / b.luma_sd : INFINITY, need = std::atof(argv[6]);
        std::printf("luma deviation ratio %.3f (need >= %.3f)\n", ratio, need);
        return ratio >= need ? kHolds : kFails;
    }
    if (cmd == "hue" && argc == 5) {
        if (!load_stats(argv, 2, &a)) return kUnreadable;
        const double need = std::atof(argv[4]);
        std::printf("neighbour hue spread %.2f degrees (need >= %.2f)\n", a.hue_rms_degrees, need);
        return a.hue_rms_degrees >= need ? kHolds : kFails;
    }
    std::fprintf(stderr, "usage: fur_look stats FUR BARE | contrast FUR BARE OTHER OTHER_BARE MIN_RATIO | "
                         "hue FUR BARE MIN_DEGREES\n");
    return kUsage;
}
