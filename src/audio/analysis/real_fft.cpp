#include "audio/analysis/real_fft.h"

#include <cassert>
#include <cmath>

namespace tribbles::audio {
namespace {

// One stage's butterflies of one block: a[k], b[k] <- a[k] +- w[k] b[k].
// The rows never overlap; restrict on the parameters (GCC ignores it on
// local pointers) lets the loop vectorise instead of running scalar.
void butterflies(float* __restrict ar, float* __restrict ai, float* __restrict br, float* __restrict bi,
                 const float* __restrict wr, const float* __restrict wi, int h) {
    for (int k = 0; k < h; ++k) {
        const float tr = br[k] * wr[k] - bi[k] * wi[k];
        const float ti = br[k] * wi[k] + bi[k] * wr[k];
        br[k] = ar[k] - tr;
        bi[k] = ai[k] - ti;
        ar[k] += tr;
        ai[k] += ti;
    }
}

// One bin of the real spectrum from Z[k] (a) and Z[h-k] (b).
inline void split_bin(float ar, float ai, float br, float bi, float wr, float wi, float& re, float& im) {
    const float er = 0.5f * (ar + br), ei = 0.5f * (ai - bi);
    const float dr = 0.5f * (ar - br), di = 0.5f * (ai + bi);
    const float pr = wr * dr - wi * di, pi = wr * di + wi * dr; // W^k D
    re = er + pi;
    im = ei - pr;
}

// Bins 1 .. h-1 (Z[h-k] read backwards: the loop still vectorises).
void split_bins(const float* __restrict zr, const float* __restrict zi, const float* __restrict wr,
                const float* __restrict wi, float* __restrict re, float* __restrict im, int h) {
    for (int k = 1; k < h; ++k) split_bin(zr[k], zi[k], zr[h - k], zi[h - k], wr[k], wi[k], re[k], im[k]);
}

} // namespace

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
        for (int start = 0; start < half_; start += len)
            butterflies(zr + start, zi + start, zr + start + h, zi + start + h, twr, twi, h);
        twr += h;
        twi += h;
    }
    // X[k] = E[k] - i W^k D[k], E = (Z[k] + conj Z[h-k]) / 2, D = (Z[k] - conj Z[h-k]) / 2.
    split_bin(zr[0], zi[0], zr[0], zi[0], split_re_[0], split_im_[0], re[0], im[0]);
    split_bins(zr, zi, split_re_.data(), split_im_.data(), re, im, half_);
    split_bin(zr[0], zi[0], zr[0], zi[0], split_re_[std::size_t(half_)], split_im_[std::size_t(half_)], re[half_],
              im[half_]);
}

} // namespace tribbles::audio
