#include "audio/analysis/beat_analyzer.h"

#include <algorithm>
#include <cmath>

#include "audio/analysis/beat_tracker.h"

namespace tribbles::audio {
namespace {

// Beats more than this far below the loud parts get no energy at all.
constexpr float kStrengthRangeDb = 30;
// Every audible beat moves the fur a little; accents move it fully.
constexpr float kBaseStrength = 0.3f;

// Weight of the low bands' onsets (below 200 Hz) added to all bands'.
constexpr float kLowWeight = 1.0f;

void rescale_to_unit_rms(std::vector<float>& x) {
    double sum2 = 0;
    for (float v : x) sum2 += double(v) * v;
    if (sum2 <= 0) return;
    const float k = float(1.0 / std::sqrt(sum2 / double(x.size())));
    for (float& v : x) v *= k;
}

float percentile(std::vector<float> v, double q) {
    if (v.empty()) return 0;
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

float peak_near(const std::vector<float>& x, double frame, int radius) {
    const int c = int(std::lround(frame));
    float m = -1e30f;
    for (int i = c - radius; i <= c + radius; ++i)
        if (i >= 0 && i < int(x.size())) m = std::max(m, x[std::size_t(i)]);
    return m;
}

} // namespace

BeatAnalyzer::BeatAnalyzer(int sample_rate, int channels)
    : sample_rate_(sample_rate), channels_(std::max(1, channels)), envelope_(sample_rate) {}

void BeatAnalyzer::push_planar(const float* const* ch, int frames) {
    if (frames <= 0) return;
    envelope_.push_mix(ch, channels_, frames);
    frames_ += frames;
}

void BeatAnalyzer::push_interleaved(const float* x, int frames) {
    if (frames <= 0) return;
    mono_.resize(std::size_t(frames));
    const float scale = 1.0f / float(channels_);
    for (int i = 0; i < frames; ++i) {
        float s = 0;
        for (int c = 0; c < channels_; ++c) s += x[std::size_t(i) * std::size_t(channels_) + std::size_t(c)];
        mono_[std::size_t(i)] = s * scale;
    }
    envelope_.push(mono_.data(), frames);
    frames_ += frames;
}

BeatTrack BeatAnalyzer::finish() const {
    BeatTrack track;
    track.duration_s = double(frames_) / sample_rate_;
    const double rate = envelope_.frame_rate();
    std::vector<float> all = normalise_onsets(envelope_.onset(), rate);
    const std::vector<float> snare = normalise_onsets(envelope_.snare(), rate);
    const std::vector<float> low = normalise_onsets(envelope_.low(), rate);
    // Kick and bass mark the beat more than what plays between: the low
    // bands' onsets count once more in what the beats are placed on.
    for (std::size_t i = 0; i < all.size(); ++i) all[i] += kLowWeight * low[i];
    rescale_to_unit_rms(all);
    const OnsetSet set{&all, &snare, &low, &envelope_.level_db(), rate};
    const Meter meter = estimate_meter(set);
    track.bpm = meter.bpm;
    track.backbeat = meter.backbeat;
    track.decay_s = BeatTrack::kDecayOfPeriod * 60.0 / meter.bpm;

    const std::vector<double> frames = track_beats(all, meter.period, meter.phase, rate);
    std::vector<float> onset, level;
    for (double f : frames) {
        const double t = envelope_.frame_time(f);
        if (t < 0 || t > track.duration_s) continue;
        track.beats.push_back(t);
        onset.push_back(std::max(0.0f, peak_near(all, f, 2)));
        level.push_back(peak_near(envelope_.level_db(), f, 2));
    }
    // Strength: how loud the beat is against the loud parts of the track
    // (a quiet intro trembles less), and how strong its onset is against the
    // typical beat (accents and downbeats reach 1).
    const float loud = percentile(level, 0.9), accent = std::max(1e-6f, percentile(onset, 0.9));
    for (std::size_t i = 0; i < track.beats.size(); ++i) {
        const float loudness = std::clamp(1.0f - (loud - level[i]) / kStrengthRangeDb, 0.0f, 1.0f);
        const float emphasis = std::min(1.0f, onset[i] / accent);
        track.strength.push_back(loudness * (kBaseStrength + (1.0f - kBaseStrength) * emphasis));
    }
    return track;
}

} // namespace tribbles::audio
