// Beat analysis: the FFT, onset timing, tempo and beats on the synthesised
// test tracks (F-measure +-70 ms), and the beat energy curve.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <complex>
#include <cstdio>
#include <vector>

#include "audio/analysis/beat_analyzer.h"
#include "audio/analysis/beat_eval.h"
#include "audio/analysis/onset_envelope.h"
#include "audio/analysis/real_fft.h"
#include "audio/synth/test_tracks.h"
#include "core/rng.h"

using namespace tribbles;
using namespace tribbles::audio;

namespace {

BeatTrack analyse(const synth::TrackSpec& spec, std::vector<double>* truth = nullptr, int block = 4096) {
    synth::TrackSynth s(spec);
    BeatAnalyzer analyzer(s.sample_rate(), s.channels());
    std::vector<float> buffer(std::size_t(block * s.channels()));
    while (const int n = s.render(buffer.data(), block)) analyzer.push_interleaved(buffer.data(), n);
    if (truth) *truth = s.beats();
    return analyzer.finish();
}

} // namespace

TEST(RealFft, MatchesTheDefinitionOfTheDft) {
    for (int n : {4, 8, 64, 512}) {
        RealFft fft(n);
        Rng rng{std::uint64_t(n)};
        std::vector<float> x(static_cast<std::size_t>(n)), re(static_cast<std::size_t>(n / 2 + 1)),
            im(static_cast<std::size_t>(n / 2 + 1));
        for (float& v : x) v = rng.uniform(-1, 1);
        fft.forward(x.data(), re.data(), im.data());
        for (int k = 0; k <= n / 2; ++k) {
            std::complex<double> sum = 0;
            for (int t = 0; t < n; ++t) sum += double(x[std::size_t(t)]) * std::polar(1.0, -2 * M_PI * k * t / n);
            EXPECT_NEAR(re[std::size_t(k)], sum.real(), 1e-4 * n) << "n " << n << " bin " << k;
            EXPECT_NEAR(im[std::size_t(k)], sum.imag(), 1e-4 * n) << "n " << n << " bin " << k;
        }
    }
}

// The envelope's frame times say when an onset happened: clicks at known
// times peak within a few ms of them, at every sample rate.
TEST(OnsetEnvelope, PeaksAtTheOnsetTimes) {
    for (int rate : {8000, 22050, 32000, 44100, 48000, 96000}) {
        OnsetEnvelope env(rate);
        const double period = 0.5;
        std::vector<float> x(std::size_t(rate * 10), 0.0f);
        Rng rng(7);
        for (int k = 1; k < 19; ++k) { // decaying noise bursts, like drum hits
            const std::size_t at = std::size_t(k * period * rate);
            for (std::size_t i = 0; i < std::size_t(rate / 10) && at + i < x.size(); ++i)
                x[at + i] = rng.uniform(-1, 1) * std::exp(-double(i) / (0.02 * rate));
        }
        env.push(x.data(), int(x.size()));
        const std::vector<float>& o = env.onset();
        double error_sum = 0;
        int found = 0;
        for (int k = 1; k < 19; ++k) {
            const double t = k * period;
            std::size_t best = 0;
            for (std::size_t i = 0; i < o.size(); ++i)
                if (std::fabs(env.frame_time(double(i)) - t) < 0.1 && (best == 0 || o[i] > o[best])) best = i;
            ASSERT_GT(best, 0u);
            error_sum += env.frame_time(double(best)) - t;
            ++found;
        }
        EXPECT_LT(std::fabs(error_sum / found), 0.008) << "mean onset timing error at " << rate << " Hz";
    }
}

TEST(BeatAnalyzer, SilenceAndNothingGiveNoBeats) {
    BeatAnalyzer empty(44100, 2);
    EXPECT_TRUE(empty.finish().beats.empty());
    BeatAnalyzer silent(44100, 1);
    std::vector<float> zeros(44100 * 5, 0.0f);
    silent.push_interleaved(zeros.data(), int(zeros.size()));
    const BeatTrack t = silent.finish();
    EXPECT_TRUE(t.beats.empty());
    EXPECT_NEAR(t.duration_s, 5.0, 1e-9);
    EXPECT_EQ(t.energy(2.0), 0.0f);
}

// The accuracy requirement: F >= 0.9 (+-70 ms) on every test track and
// >= 0.95 on average, across 70-180 BPM with the traps each track sets.
TEST(BeatAnalyzer, FindsTheBeatsOfEveryTestTrack) {
    double sum = 0;
    int count = 0;
    for (const synth::TestTrack& tt : synth::beat_test_tracks(30)) {
        std::vector<double> truth;
        const BeatTrack track = analyse(tt.spec, &truth);
        const BeatScore s = score_beats(track.beats, truth);
        std::printf("  %-20s %5.1f BPM  found %6.1f BPM  F %.3f  (P %.2f R %.2f)  %s\n", tt.spec.name.c_str(), tt.spec.bpm,
                    track.bpm, s.f, s.precision, s.recall, tt.trap);
        EXPECT_GE(s.f, 0.9) << tt.spec.name << ": " << tt.trap;
        sum += s.f;
        ++count;
    }
    std::printf("  mean F %.3f over %d tracks\n", sum / count, count);
    EXPECT_GE(sum / count, 0.95);
}

// Streaming: neither the synthesiser's output nor the analysis depends on
// how the audio is cut into blocks.
TEST(BeatAnalyzer, BlockSizeDoesNotMatter) {
    const synth::TrackSpec spec = synth::beat_test_tracks(12)[5].spec;
    auto render = [&](int block) {
        synth::TrackSynth s(spec);
        std::vector<float> all, buffer(std::size_t(block * s.channels()));
        while (const int n = s.render(buffer.data(), block))
            all.insert(all.end(), buffer.begin(), buffer.begin() + std::ptrdiff_t(n * s.channels()));
        return all;
    };
    const std::vector<float> pcm = render(4096);
    ASSERT_EQ(pcm, render(333));
    auto run = [&](int block) {
        BeatAnalyzer analyzer(spec.sample_rate, spec.channels);
        const int frames = int(pcm.size()) / spec.channels;
        for (int at = 0; at < frames; at += block)
            analyzer.push_interleaved(pcm.data() + std::size_t(at * spec.channels), std::min(block, frames - at));
        return analyzer.finish();
    };
    const BeatTrack a = run(4096), b = run(333);
    EXPECT_EQ(a.beats, b.beats);
    EXPECT_EQ(a.strength, b.strength);
    EXPECT_FALSE(a.beats.empty());
}

TEST(BeatTrack, EnergyPeaksOnBeatsAndDecays) {
    BeatTrack t;
    t.beats = {1.0, 1.5, 2.0};
    t.strength = {1.0f, 0.5f, 0.8f};
    t.decay_s = 0.1;
    EXPECT_FLOAT_EQ(t.energy(1.0), 1.0f);
    EXPECT_FLOAT_EQ(t.energy(1.5), 0.5f);
    EXPECT_FLOAT_EQ(t.energy(2.0), 0.8f);
    EXPECT_EQ(t.energy(0.5), 0.0f);                       // before the first beat's attack
    EXPECT_GT(t.energy(0.99), 0.0f);                      // rising into it
    EXPECT_LT(t.energy(1.2), t.energy(1.1));              // decaying after it
    EXPECT_NEAR(t.energy(1.1), std::exp(-1.0), 1e-6);
    EXPECT_EQ(t.energy(std::nan("")), 0.0f);
    EXPECT_EQ(t.last_beat_strength(1.7), 0.5f);
    // Continuous: no jumps anywhere, always within 0..1.
    float previous = t.energy(0.0);
    for (double x = 0.0; x < 3.0; x += 1e-5) {
        const float e = t.energy(x);
        ASSERT_GE(e, 0.0f);
        ASSERT_LE(e, 1.0f);
        ASSERT_LT(std::fabs(e - previous), 0.01f) << "jump at " << x;
        previous = e;
    }
}

// Strengths follow loudness: a quiet intro trembles less than the band.
TEST(BeatAnalyzer, QuietBeatsAreWeaker) {
    synth::TrackSpec spec = synth::beat_test_tracks(30)[0].spec;
    spec.intro_beats = 16;
    spec.intro_db = -20;
    std::vector<double> truth;
    const BeatTrack t = analyse(spec, &truth);
    double quiet = 0, loud = 0;
    int nq = 0, nl = 0;
    for (std::size_t i = 0; i < t.beats.size(); ++i) {
        if (t.beats[i] < truth[14]) quiet += t.strength[i], ++nq;
        else if (t.beats[i] > truth[20]) loud += t.strength[i], ++nl;
    }
    ASSERT_GT(nq, 0);
    ASSERT_GT(nl, 0);
    EXPECT_LT(quiet / nq, 0.6 * (loud / nl));
}
