#include "audio/analysis/onset_envelope.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tribbles::audio {
namespace {

constexpr double kAnalysisRate = 11025; // Hz, the rate the input is decimated towards
constexpr double kFrameRate = 86.13;    // frames per second (11.6 ms: a hop of 128 at 11025 Hz)
constexpr int kBands = 24;
// The analysis window: 46 ms at 11025 Hz (512 samples), never above 60 ms
// (sharp enough in time for +-70 ms beats, fine enough in frequency to
// separate kick from bass).
constexpr double kMaxWindowSeconds = 0.06;
constexpr double kLowHz = 30, kHighHz = 5000;
constexpr double kSnareLowHz = 1000; // snare and clap bands: 1 kHz up
constexpr double kBassHighHz = 200;  // kick and bass bands: up to 200 Hz
// Memory of each band's peak follower (adaptive whitening): 3 s scored
// better on the real-music corpus than 1 s (mean F 0.787 against 0.748).
constexpr double kWhiteningSeconds = 3;
// Added to each band's peak: -70 dB below a full-scale sine, so digital
// silence and codec noise divide by something and produce no flux.
constexpr float kMagnitudeFloor = 3e-4f;

// out[i] = a[i] * b[i]: restrict on the parameters lets the loop vectorise.
void multiply(const float* __restrict a, const float* __restrict b, float* __restrict out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = a[i] * b[i];
}

// p[k] = (re[k]^2 + im[k]^2) * scale, vectorised likewise.
void power_spectrum(const float* __restrict re, const float* __restrict im, float scale, float* __restrict p,
                    std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) p[k] = (re[k] * re[k] + im[k] * im[k]) * scale;
}

double mel(double hz) { return 2595.0 * std::log10(1.0 + hz / 700.0); }

// The largest power of two not above n.
int power_of_two_below(double n) {
    int p = 1;
    while (p * 2 <= n) p <<= 1;
    return p;
}

} // namespace

OnsetEnvelope::OnsetEnvelope(int sample_rate)
    : decimation_(std::max(1, int(sample_rate / kAnalysisRate + 0.5))),
      rate_(double(sample_rate) / decimation_),
      hop_(std::max(1, int(rate_ / kFrameRate + 0.5))),
      fft_size_(power_of_two_below(kMaxWindowSeconds * rate_)),
      fft_(fft_size_) {
    const int d = decimation_;
    const float norm = 1.0f / float(d * d);
    for (int j = 0; j < 2 * d - 1; ++j) fir_.push_back(float(d - std::abs(j - (d - 1))) * norm);
    block_.assign(fir_.size() - 1, 0.0f); // silence before the first sample

    ring_.assign(std::size_t(fft_size_), 0.0f);
    frame_.resize(std::size_t(fft_size_));
    window_.resize(std::size_t(fft_size_));
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < fft_size_; ++i) window_[std::size_t(i)] = float(0.5 - 0.5 * std::cos(2 * pi * (i + 0.5) / fft_size_));
    spectrum_re_.resize(std::size_t(fft_size_ / 2 + 1));
    spectrum_im_.resize(std::size_t(fft_size_ / 2 + 1));

    // Mel-spaced bands from 30 Hz to 5 kHz (or Nyquist); bands too narrow to
    // hold a bin are dropped, so every band holds at least one.
    const double nyquist = rate_ / 2, high = std::min(kHighHz, nyquist * 0.98);
    const double mel_lo = mel(kLowHz), mel_hi = mel(high);
    bin_band_.assign(spectrum_re_.size(), -1);
    int last_raw = -1;
    for (std::size_t k = 1; k < spectrum_re_.size(); ++k) {
        const double hz = double(k) * rate_ / fft_size_;
        if (hz < kLowHz || hz > high) continue;
        const int raw = std::min(kBands - 1, int(kBands * (mel(hz) - mel_lo) / (mel_hi - mel_lo)));
        if (raw != last_raw) ++band_count_;
        last_raw = raw;
        bin_band_[k] = band_count_ - 1;
    }
    band_power_.assign(std::size_t(band_count_), 0.0f);
    power_.assign(spectrum_re_.size(), 0.0f);
    band_first_bin_.assign(std::size_t(band_count_) + 1, 0);
    for (std::size_t k = bin_band_.size(); k-- > 0;) // each band's lowest bin; the end after the last
        if (bin_band_[k] >= 0) band_first_bin_[std::size_t(bin_band_[k])] = int(k);
    for (std::size_t k = 0; k < bin_band_.size(); ++k)
        if (bin_band_[k] >= 0) band_first_bin_[std::size_t(band_count_)] = int(k) + 1;
    band_mag_.assign(std::size_t(band_count_), 0.0f);
    prev_mag_.assign(std::size_t(band_count_), 0.0f);
    band_bins_.assign(std::size_t(band_count_), 0);
    band_is_snare_.assign(std::size_t(band_count_), 0);
    band_is_low_.assign(std::size_t(band_count_), 0);
    for (std::size_t k = 0; k < bin_band_.size(); ++k) {
        const int b = bin_band_[k];
        if (b < 0) continue;
        ++band_bins_[std::size_t(b)];
        const double hz = double(k) * rate_ / fft_size_;
        if (hz >= kSnareLowHz) band_is_snare_[std::size_t(b)] = 1;
        if (hz < kBassHighHz) band_is_low_[std::size_t(b)] = 1;
    }
    for (std::size_t b = 0; b < band_is_snare_.size(); ++b) {
        snare_band_count_ += band_is_snare_[b];
        low_band_count_ += band_is_low_[b];
    }
    band_peak_.assign(std::size_t(band_count_), 0.0f);
    peak_release_ = float(std::exp(-1.0 / (kWhiteningSeconds * frame_rate())));
}

double OnsetEnvelope::frame_time(double frame) const {
    // Frame n is analysed once (n + 1) hops of decimated samples are in; its
    // window ends there. Decimated sample m stands for input time m / rate_
    // (the triangle filter is centred on it). The flux of a hit peaks in the
    // frame whose window is centred on it: the Hann-weighted magnitude then
    // rises fastest (measured with synthesised drum hits at six sample rates,
    // tests/unit/beat_analysis_test.cpp: mean error under 8 ms).
    const double window_end = (frame + 1) * hop_;
    return (window_end - fft_size_ / 2.0) / rate_;
}

void OnsetEnvelope::push(const float* mono, int count) { push_mix(&mono, 1, count); }

void OnsetEnvelope::push_mix(const float* const* channels, int channel_count, int count) {
    if (count <= 0 || channel_count <= 0) return;
    // block_ = the last taps - 1 samples of the previous blocks, then this
    // block mixed to mono: every filter window is contiguous. (It only
    // grows: resizing down and up would clear it for every block.)
    const std::size_t keep = fir_.size() - 1;
    if (block_.size() < keep + std::size_t(count)) block_.resize(keep + std::size_t(count));
    float* mix = block_.data() + keep;
    std::copy(channels[0], channels[0] + count, mix);
    for (int c = 1; c < channel_count; ++c) { // channel by channel: the loop vectorises
        const float* x = channels[c];
        for (int i = 0; i < count; ++i) mix[i] += x[i];
    }
    if (channel_count > 1) {
        const float scale = 1.0f / float(channel_count);
        for (int i = 0; i < count; ++i) mix[i] *= scale;
    }
    const float* fir = fir_.data();
    const int taps = int(fir_.size());
    // The next analysis sample ends on the input sample decimation_ - 1 -
    // phase_ from here (the filter window block_[i .. i + taps) ends on input i).
    for (int i = decimation_ - 1 - phase_; i < count; i += decimation_) {
        const float* h = block_.data() + i;
        float y = 0;
        for (int j = 0; j < taps; ++j) y += fir[j] * h[j];
        ring_[std::size_t(ring_pos_)] = y;
        ring_pos_ = ring_pos_ + 1 == fft_size_ ? 0 : ring_pos_ + 1;
        if (++since_frame_ == hop_) {
            since_frame_ = 0;
            analyse_frame();
        }
    }
    phase_ = int((phase_ + std::int64_t(count)) % decimation_);
    std::copy(mix + count - keep, mix + count, block_.begin());
}

void OnsetEnvelope::analyse_frame() {
    const std::size_t n = std::size_t(fft_size_);
    const std::size_t split = n - std::size_t(ring_pos_); // ring_pos_ is the oldest sample
    multiply(window_.data(), ring_.data() + ring_pos_, frame_.data(), split);
    multiply(window_.data() + split, ring_.data(), frame_.data() + split, n - split);
    fft_.forward(frame_.data(), spectrum_re_.data(), spectrum_im_.data());

    // A full-scale sine under the Hann window peaks at |X| = N/4: scale so it reads 1.
    const float scale = 16.0f / float(fft_size_) / float(fft_size_);
    power_spectrum(spectrum_re_.data(), spectrum_im_.data(), scale, power_.data(), power_.size());
    float total = 0;
    for (std::size_t k = 1; k < power_.size(); ++k) total += power_[k];
    for (std::size_t b = 0; b < band_power_.size(); ++b) { // a band's bins are contiguous
        float sum = 0;
        for (int k = band_first_bin_[b]; k < band_first_bin_[b + 1]; ++k) sum += power_[std::size_t(k)];
        band_power_[b] = sum;
    }
    // Adaptive whitening (Stowell and Plumbley, "Adaptive whitening for
    // improved real-time audio onset detection", ICMC 2007): each band's rise
    // is measured against that band's own recent peak (a follower falling by
    // 1/e in kWhiteningSeconds), so a quiet intro is judged against itself,
    // and a loud sustained bass or pad does not drown the drum hits of the
    // other bands.
    float flux = 0, snare = 0, low = 0;
    for (std::size_t b = 0; b < band_power_.size(); ++b) {
        band_mag_[b] = std::sqrt(band_power_[b] / float(band_bins_[b]));
        band_peak_[b] = std::max(band_mag_[b], band_peak_[b] * peak_release_);
        const float rise = std::max(0.0f, band_mag_[b] - prev_mag_[b]) / (band_peak_[b] + kMagnitudeFloor);
        flux += rise;
        if (band_is_snare_[b]) snare += rise;
        if (band_is_low_[b]) low += rise;
    }
    band_mag_.swap(prev_mag_);
    // Until the window is full, it fills with the music's start: that is not
    // an onset (noise from the first sample would be one).
    if (flux_.size() < std::size_t(fft_size_ / hop_)) flux = snare = low = 0;
    flux_.push_back(flux / float(band_count_));
    snare_.push_back(snare / float(std::max(1, snare_band_count_)));
    low_.push_back(low / float(std::max(1, low_band_count_)));
    level_.push_back(10.0f * std::log10(total + 1e-12f));
}

} // namespace tribbles::audio
