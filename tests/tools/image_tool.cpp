// Test helper: compares PNGs for the golden-image tests.
//   image_tool compare GOLDEN ACTUAL DIFF [MIN_PSNR MAX_FRACTION_OFF THRESHOLD]
//   image_tool identical A B
//   image_tool differ A B [MIN_FRACTION [THRESHOLD]]
//        the opposite: some pixel differs (or at least MIN_FRACTION of the
//        pixels have a channel off by more than THRESHOLD/255, default 8)
//   image_tool not-blank IMAGE [WIDTHxHEIGHT]
//   image_tool darker DARK BRIGHT MIN_DIFFERENCE   (mean luminance, 0..1)
// Exit 0 when the check holds, 1 when it does not, 2 on bad usage, 3 when an
// image cannot be read (missing, corrupt): never an answer either way, so
// `differ` and a shell's `! identical` cannot pass on a missing file.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/image_compare.h"

using namespace tribbles;

namespace {

constexpr int kHolds = 0, kFails = 1, kUsage = 2, kUnreadable = 3;

bool load(const char* path, Image* img) {
    std::string error;
    if (read_png(path, img, &error)) return true;
    std::fprintf(stderr, "%s\n", error.c_str());
    return false;
}

int compare(int argc, char** argv) {
    if (argc < 5) return 2;
    const double min_psnr = argc > 5 ? std::atof(argv[5]) : 40.0;
    const double max_off = argc > 6 ? std::atof(argv[6]) : 0.001;
    const int threshold = argc > 7 ? std::atoi(argv[7]) : 8;
    Image golden, actual;
    if (!load(argv[2], &golden) || !load(argv[3], &actual)) return kUnreadable;
    if (golden.width != actual.width || golden.height != actual.height) {
        std::fprintf(stderr, "size differs: golden %dx%d, actual %dx%d\n", golden.width, golden.height, actual.width,
                     actual.height);
        return 1;
    }
    const ImageDifference d = compare_images(golden, actual, threshold);
    const bool ok = d.psnr_db >= min_psnr && d.fraction_off <= max_off;
    std::printf("PSNR %.2f dB (need >= %.1f), %.4f%% of pixels off by more than %d/255 (need <= %.4f%%), worst %g/255\n",
                d.psnr_db, min_psnr, d.fraction_off * 100, threshold, max_off * 100, d.max_channel_error);
    if (!ok) {
        std::string error;
        if (write_png(argv[4], d.diff, &error)) std::printf("actual: %s\ndiff:   %s\n", argv[3], argv[4]);
        else std::fprintf(stderr, "%s\n", error.c_str());
    }
    return ok ? 0 : 1;
}

int identical(int argc, char** argv) {
    Image a, b;
    if (argc < 4) return kUsage;
    if (!load(argv[2], &a) || !load(argv[3], &b)) return kUnreadable;
    const bool same = a.width == b.width && a.height == b.height && a.rgba == b.rgba;
    if (!same) std::printf("%s and %s differ\n", argv[2], argv[3]);
    return same ? kHolds : kFails;
}

int differ(int argc, char** argv) {
    Image a, b;
    if (argc < 4) return kUsage;
    if (!load(argv[2], &a) || !load(argv[3], &b)) return kUnreadable;
    if (a.width != b.width || a.height != b.height) return kHolds;
    if (argc < 5) {
        if (a.rgba == b.rgba) std::printf("%s and %s are identical\n", argv[2], argv[3]);
        return a.rgba == b.rgba ? kFails : kHolds;
    }
    const double need = std::atof(argv[4]);
    const int threshold = argc > 5 ? std::atoi(argv[5]) : 8;
    const ImageDifference d = compare_images(a, b, threshold);
    std::printf("%.4f%% of pixels off by more than %d/255 (need >= %.4f%%)\n", d.fraction_off * 100, threshold,
                need * 100);
    return d.fraction_off >= need ? kHolds : kFails;
}

int not_blank(int argc, char** argv) {
    Image img;
    if (argc < 3) return kUsage;
    if (!load(argv[2], &img)) return kUnreadable;
    if (argc > 3) {
        int w = 0, h = 0;
        if (std::sscanf(argv[3], "%dx%d", &w, &h) != 2 || w != img.width || h != img.height) {
            std::printf("%s is %dx%d, expected %s\n", argv[2], img.width, img.height, argv[3]);
            return 1;
        }
    }
    if (is_uniform(img)) {
        std::printf("%s is blank (one colour)\n", argv[2]);
        return 1;
    }
    return 0;
}

double mean_luminance(const Image& img) {
    double sum = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.pixel(x, y);
            sum += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
        }
    return img.empty() ? 0 : sum / (double(img.width) * img.height);
}

int darker(int argc, char** argv) {
    Image dark, bright;
    if (argc < 5) return kUsage;
    if (!load(argv[2], &dark) || !load(argv[3], &bright)) return kUnreadable;
    const double a = mean_luminance(dark), b = mean_luminance(bright), need = std::atof(argv[4]);
    std::printf("mean luminance %s %.4f, %s %.4f: darker by %.4f (need >= %.4f)\n", argv[2], a, argv[3], b, b - a,
                need);
    return b - a >= need ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    int r = kUsage;
    if (cmd == "compare") r = compare(argc, argv);
    else if (cmd == "identical") r = identical(argc, argv);
    else if (cmd == "differ") r = differ(argc, argv);
    else if (cmd == "not-blank") r = not_blank(argc, argv);
    else if (cmd == "darker") r = darker(argc, argv);
    if (r == kUsage) std::fprintf(stderr, "usage: image_tool compare|identical|differ|not-blank|darker ...\n");
    return r;
}
