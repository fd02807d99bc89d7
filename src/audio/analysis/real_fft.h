// A radix-2 real FFT: the N real samples are packed into N/2 complex values,
// transformed by an iterative Cooley-Tukey FFT and split into the N/2+1 bins
// of the real spectrum (the classic "two for one" trick: half the work of a
// complex FFT). Real and imaginary parts live in separate arrays and each
// stage's twiddles are tabulated contiguously, so the butterfly loops
// vectorise.
#pragma once
#include <vector>

namespace tribbles::audio {

class RealFft {
public:
    explicit RealFft(int size); // a power of two, >= 4
    int size() const { return n_; }
    // in: size() samples. re, im: size()/2 + 1 bins each, unnormalised (a
    // cosine of amplitude A at bin k gives |X[k]| = A * size / 2).
    void forward(const float* in, float* re, float* im);

private:
    int n_, half_;
    std::vector<int> bit_reverse_;
    std::vector<float> twiddle_re_, twiddle_im_; // stage by stage: exp(-2 pi i k / len), k < len/2
    std::vector<float> split_re_, split_im_;     // exp(-2 pi i k / n), k <= half
    std::vector<float> zr_, zi_;
};

} // namespace tribbles::audio
