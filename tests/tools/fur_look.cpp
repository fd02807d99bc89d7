// Measures how fur reads in an image (issue 19): on the pixels the fur covers
// (where a render differs from the same render with fur.enabled=0 by more
// than 4/255 in some channel), the luma contrast (standard deviation of
// Y' = 0.2126 R + 0.7152 G + 0.0722 B, display values 0..255); and the
// colour hairs add, from two renders of the same frame that differ only in
// per-hair colour: the RMS change of chromaticity (R, G) / (R + G + B), in
// thousandths, over fur pixels bright enough for it to mean something
// (R + G + B >= 120 in both). Hairs that differ in brightness only leave
// chromaticity alone, so this reads their hue and saturation, not shade.
// (A single image cannot show it: one 8-bit step of a mid-brown pixel moves
// its chromaticity by ~5 thousandths, more than hairs blended along a view
// ray keep.)
//   fur_look stats FUR BARE
//   fur_look contrast FUR BARE OTHER OTHER_BARE MIN_RATIO
//        holds when FUR's luma deviation is at least MIN_RATIO times OTHER's
//   fur_look hue FUR OTHER BARE MIN_SPREAD
//        holds when the chromaticity change from OTHER to FUR is at least MIN_SPREAD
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
};

const std::uint8_t* px(const Image& img, int x, int y) { return &img.rgba[(std::size_t(y) * img.width + x) * 4]; }

bool is_fur(const Image& fur, const Image& bare, int x, int y) {
    const std::uint8_t *a = px(fur, x, y), *b = px(bare, x, y);
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(a[c]) - int(b[c])) > kMaskThreshold) return true;
    return false;
}

// Chromaticity (r, g) of a pixel in thousandths; false where it is too dark.
bool chromaticity(const std::uint8_t* p, double* r, double* g) {
    const int sum = p[0] + p[1] + p[2];
    if (sum < 120) return false;
    *r = 1000.0 * p[0] / sum, *g = 1000.0 * p[1] / sum;
    return true;
}

// RMS chromaticity change from `b` to `a` over fur pixels bright in both.
double colour_change(const Image& a, const Image& b, const Image& bare) {
    double sum2 = 0, ra, ga, rb, gb;
    long n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (is_fur(a, bare, x, y) && chromaticity(px(a, x, y), &ra, &ga) && chromaticity(px(b, x, y), &rb, &gb))
                sum2 += (ra - rb) * (ra - rb) + (ga - gb) * (ga - gb), ++n;
    std::printf("colour change over %ld fur pixels: %.2f thousandths\n", n, n ? std::sqrt(sum2 / n) : 0.0);
    return n ? std::sqrt(sum2 / n) : -1;
}

FurStats measure(const Image& fur, const Image& bare) {
    FurStats s;
    double sum = 0, sum2 = 0;
    for (int y = 0; y < fur.height; ++y)
        for (int x = 0; x < fur.width; ++x) {
            if (!is_fur(fur, bare, x, y)) continue;
            const std::uint8_t* p = px(fur, x, y);
            const double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            sum += luma, sum2 += luma * luma, ++s.pixels;
        }
    if (s.pixels > 0) {
        s.luma_mean = sum / s.pixels;
        s.luma_sd = std::sqrt(std::max(0.0, sum2 / s.pixels - s.luma_mean * s.luma_mean));
    }
    return s;
}

// Reads two PNGs of one size; false (and why on stderr) if it cannot.
bool load_pair(const char* path_a, const char* path_b, Image* a, Image* b) {
    std::string error;
    if (!read_png(path_a, a, &error) || !read_png(path_b, b, &error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    if (a->width == b->width && a->height == b->height) return true;
    std::fprintf(stderr, "%s and %s differ in size\n", path_a, path_b);
    return false;
}

// Reads FUR and BARE at argv[i], argv[i+1] and measures; false if unreadable or no fur.
bool load_stats(char** argv, int i, FurStats* out) {
    Image fur, bare;
    if (!load_pair(argv[i], argv[i + 1], &fur, &bare)) return false;
    *out = measure(fur, bare);
    std::printf("%s: fur_pixels=%ld luma_mean=%.2f luma_sd=%.2f\n", argv[i], out->pixels, out->luma_mean, out->luma_sd);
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
    if (cmd == "hue" && argc == 6) {
        Image fur, other, bare;
        if (!load_pair(argv[2], argv[3], &fur, &other) || !load_pair(argv[2], argv[4], &fur, &bare)) return kUnreadable;
        const double change = colour_change(fur, other, bare), need = std::atof(argv[5]);
        if (change < 0) return kUnreadable;
        std::printf("(need >= %.2f)\n", need);
        return change >= need ? kHolds : kFails;
    }
    std::fprintf(stderr, "usage: fur_look stats FUR BARE | contrast FUR BARE OTHER OTHER_BARE MIN_RATIO | "
                         "hue FUR OTHER BARE MIN_SPREAD\n");
    return kUsage;
}
