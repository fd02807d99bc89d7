// Onset strength by band-wise spectral flux, streamed: samples in at any
// rate, one envelope value out per ~11.6 ms frame.
//
// Why this envelope: spectral flux (the summed rise of spectral magnitude) is
// the simple onset function that held up best in comparative studies (Dixon,
// "Onset detection revisited", DAFx 2006; Bello et al. 2005). The choices
// that fit it to beat tracking:
//  - the input is low-passed and decimated to ~11 kHz. Kick, snare, bass and
//    chords, which carry the beat, live below 5 kHz; hi-hats and cymbals
//    above carry the fast subdivisions that pull trackers to double tempo or
//    onto off-beats. It also makes the FFT 4x cheaper.
//  - magnitudes are summed into ~24 mel-spaced bands before the flux: a note
//    change or a drum hit moves a whole band; noise flickering from bin to
//    bin mostly cancels inside one.
//  - the flux is of linear magnitude, each band's rise divided by that
//    band's recent peak (adaptive whitening, Stowell and Plumbley 2007: a
//    peak follower with a 3 s release). Linear within a band, so a loud kick
//    outweighs a quiet bass note between the beats (log flux counted them
//    alike and locked onto off-beats); whitened, so a quiet intro marks its
//    beats as clearly as the chorus and a band that is loud throughout does
//    not drown the others.
// Two more envelopes hold the flux of the 1-5 kHz bands, where snares and
// claps crack, and of the bands below 200 Hz, where kick and bass thump: the
// tempo estimate looks at them for the backbeat.
#pragma once
#include <vector>

#include "audio/analysis/real_fft.h"

namespace tribbles::audio {

class OnsetEnvelope {
public:
    explicit OnsetEnvelope(int sample_rate);

    // Mono samples at the input rate, any block size.
    void push(const float* mono, int count);
    // Planar channels (channels[c][i], i < count), mixed to mono here.
    void push_mix(const float* const* channels, int channel_count, int count);

    double frame_rate() const { return rate_ / hop_; }           // envelope frames per second
    double frame_time(double frame) const;                       // seconds of an onset the frame peaks for
    const std::vector<float>& onset() const { return flux_; }     // all bands, >= 0
    const std::vector<float>& snare() const { return snare_; }    // 1-5 kHz bands, >= 0
    const std::vector<float>& low() const { return low_; }        // 30-200 Hz bands, >= 0
    const std::vector<float>& level_db() const { return level_; } // frame power, dB re a full-scale sine
    std::size_t frames() const { return flux_.size(); }

    int decimation() const { return decimation_; }
    int fft_size() const { return fft_size_; }
    int hop() const { return hop_; }

private:
    void analyse_frame();

    int decimation_;        // input samples per analysis sample
    double rate_;           // analysis sample rate, Hz
    int hop_, fft_size_;
    // Decimation filter: a triangle (two cascaded boxes of `decimation_`
    // samples, -26 dB side lobes), evaluated once per output sample.
    std::vector<float> fir_;
    std::vector<float> block_; // the filter's history and the block being pushed
    int phase_ = 0;            // input samples since the last analysis sample
    // The analysis frame: a ring of the last fft_size_ decimated samples.
    std::vector<float> ring_;
    int ring_pos_ = 0, since_frame_ = 0;
    RealFft fft_;
    std::vector<float> window_, frame_;
    std::vector<float> spectrum_re_, spectrum_im_;
    std::vector<int> bin_band_;        // band of each bin, -1: outside 30 Hz..5 kHz
    std::vector<int> band_bins_;       // bins per band
    std::vector<int> band_first_bin_;  // band b holds bins [first[b], first[b + 1]): bands are contiguous
    std::vector<float> power_;         // the frame's power spectrum
    std::vector<char> band_is_snare_;  // band reaches into 1-5 kHz
    std::vector<char> band_is_low_;    // band reaches below 200 Hz
    int band_count_ = 0, snare_band_count_ = 0, low_band_count_ = 0;
    std::vector<float> band_power_, band_mag_, prev_mag_;
    std::vector<float> band_peak_; // adaptive whitening: each band's recent peak magnitude
    float peak_release_ = 0;
    std::vector<float> flux_, snare_, low_, level_;
};

} // namespace tribbles::audio
