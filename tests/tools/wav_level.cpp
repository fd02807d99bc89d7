// wav_level FILE.wav MIN_RMS: prints the RMS level of a 16-bit or float WAV
// (what OpenAL Soft's wave backend writes) and exits 1 below MIN_RMS.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: wav_level FILE.wav MIN_RMS\n");
        return 2;
    }
    std::FILE* f = std::fopen(argv[1], "rb");
    if (!f) {
        std::fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    std::vector<unsigned char> b;
    unsigned char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) b.insert(b.end(), buf, buf + n);
    std::fclose(f);
    auto u16 = [&](std::size_t at) { return unsigned(b[at] | b[at + 1] << 8); };
    auto u32 = [&](std::size_t at) { return std::uint32_t(u16(at) | u16(at + 2) << 16); };
    int bits = 0, format = 0, rate = 0;
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t at = 12; b.size() >= 12 && at + 8 <= b.size();) {
        const std::uint32_t size = u32(at + 4);
        if (!std::memcmp(&b[at], "fmt ", 4)) {
            format = int(u16(at + 8));
            rate = int(u32(at + 12));
            bits = int(u16(at + 22));
            if (format == 0xFFFE) format = int(u16(at + 32));
        } else if (!std::memcmp(&b[at], "data", 4)) {
            const std::size_t end = std::min(b.size(), at + 8 + (size ? size : b.size()));
            for (std::size_t p = at + 8; p + std::size_t(bits / 8) <= end; p += std::size_t(bits / 8)) {
                double v = 0;
                if (bits == 16) v = std::int16_t(u16(p)) / 32768.0;
                else if (bits == 32 && format == 3) {
                    float x;
                    std::memcpy(&x, &b[p], 4);
                    v = x;
                }
                sum += v * v;
                ++count;
            }
            break;
        }
        at += 8 + size + (size & 1);
    }
    const double rms = count ? std::sqrt(sum / double(count)) : 0;
    std::printf("%s: %.2f s at %d Hz, RMS %.4f\n", argv[1], rate ? double(count) / 2 / rate : 0.0, rate, rms);
    return rms >= std::atof(argv[2]) ? 0 : 1;
}
