#include "audio/analysis/real_fft.h"

#include <cassert>
#include <cmath>

namespace tribbles::audio {

RealFft::RealFft(int size) : n_(size), half_(size / 2) {
    assert(size >= 4 && (size & (size - 1)) == 0);
    int bits = 0;
    while ((1 << bits) < half_) ++bits;
    bit_reverse_.resize(std::size_t(half_));
    for (int i = 0; i < half_; ++i) {
        int r = 0;
        for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1) << (bits - 1 - b);
        bit_reverse_[std::size_t(i)] = r;
    }
    const double pi = 3.14159265358979323846;
    for (int len = 2; len <= half_; len <<= 1)
        for (int k = 0; k < len / 2; ++k) {
            twiddle_re_.push_back(float(std::cos(-2 * pi * k / len)));
            twiddle_im_.push_back(float(std::sin(-2 * pi * k / len)));
        }
    for (int k = 0; k <= half_; ++k) {
        split_re_.push_back(float(std::cos(-2 * pi * k / n_)));
        split_im_.push_back(float(std::sin(-2 * pi * k / n_)));
    }
    zr_.resize(std::size_t(half_));
    zi_.resize(std::size_t(half_));
}

void RealFft::forward(const float* in, float* re, float* im) {
    float* zr = zr_.data();
    float* zi = zi_.data();
    // z[m] = x[2m] + i x[2m+1], in bit-reversed order for the in-place FFT.
    for (int m = 0; m < half_; ++m) {
        const int r = bit_reverse_[std::size_t(m)];
        zr[r] = in[2 * m];
        zi[r] = in[2 * m + 1];
    }
    const float* twr = twiddle_re_.data();
    const float* twi = twiddle_im_.data();
    int len = 2;
    if (half_ >= 4) {
        // The first two stages as one radix-4 pass: their twiddles are 1 and
        // -i, so no multiplications, and no loop of one or two butterflies.
        for (int s = 0; s < half_; s += 4) {
            const float ar = zr[s] + zr[s + 1], ai = zi[s] + zi[s + 1];
            const float br = zr[s] - zr[s + 1], bi = zi[s] - zi[s + 1];
            const float cr = zr[s + 2] + zr[s + 3], ci = zi[s + 2] + zi[s + 3];
            const float dr = zr[s + 2] - zr[s + 3], di = zi[s + 2] - zi[s + 3];
            zr[s] = ar + cr, zi[s] = ai + ci;
            zr[s + 2] = ar - cr, zi[s + 2] = ai - ci;
            zr[s + 1] = br + di, zi[s + 1] = bi - dr; // b + (-i) d
            zr[s + 3] = br - di, zi[s + 3] = bi + dr;
        }
        twr += 1 + 2;
        twi += 1 + 2;
        len = 8;
    }
    for (; len <= half_; len <<= 1) {
        const int h = len / 2;
        for (int start = 0; start < half_; start += len) {
            float* ar = zr + start;
            float* ai = zi + start;
            float* br = zr + start + h;
            float* bi = zi + start + h;
            for (int k = 0; k < h; ++k) { // contiguous in k: vectorises for the long stages
                const float tr = br[k] * twr[k] - bi[k] * twi[k];
                const float ti = br[k] * twi[k] + bi[k] * twr[k];
                br[k] = ar[k] - tr;
                bi[k] = ai[k] - ti;
                ar[k] += tr;
                ai[k] += ti;
            }
        }
        twr += h;
        twi += h;
    }
    // X[k] = E[k] - i W^k D[k], E = (Z[k] + conj Z[h-k]) / 2, D = (Z[k] - conj Z[h-k]) / 2.
    for (int k = 0; k <= half_; ++k) {
        const int a = k == half_ ? 0 : k, b = k == 0 ? 0 : half_ - k;
        const float er = 0.5f * (zr[a] + zr[b]), ei = 0.5f * (zi[a] - zi[b]);
        const float dr = 0.5f * (zr[a] - zr[b]), di = 0.5f * (zi[a] + zi[b]);
        const float wr = split_re_[std::size_t(k)], wi = split_im_[std::size_t(k)];
        const float pr = wr * dr - wi * di, pi = wr * di + wi * dr; // W^k D
        re[k] = er + pi;
        im[k] = ei - pr;
    }
}

} // namespace tribbles::audio
