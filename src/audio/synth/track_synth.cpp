#include "audio/synth/track_synth.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"

namespace tribbles::synth {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kBlock = 512;
constexpr double kTailSeconds = 1.5; // the last notes ring out after the last beat

enum class Part { Kick, Snare, ClosedHat, OpenHat, Bass, Chord, Lead };

double db_to_gain(double db) { return std::pow(10.0, db / 20.0); }
double midi_hz(int note) { return 440.0 * std::pow(2.0, (note - 69) / 12.0); }

int step_velocity(const std::string& pattern, std::int64_t step) {
    if (pattern.empty()) return 0;
    const char c = pattern[std::size_t(step % std::int64_t(pattern.size()))];
    return c >= '1' && c <= '9' ? c - '0' : 0;
}

// Position of a 16th step inside its beat, in beats, with swing: the off-beat
// eighth moves by `swing`, the 16ths between move half as far.
double swung_offset(int step_in_beat, double swing) {
    static const double straight[4] = {0.0, 0.25, 0.5, 0.75};
    static const double moved[4] = {0.0, 0.5, 1.0, 0.5};
    return straight[step_in_beat] + moved[step_in_beat] * swing;
}

// Diatonic triads of a major key, as semitones above the key's root.
const int kScale[7] = {0, 2, 4, 5, 7, 9, 11};
const int kProgressions[4][4] = {{0, 4, 5, 3}, {5, 3, 0, 4}, {0, 5, 3, 4}, {1, 4, 0, 5}};
const int kPentatonic[5] = {0, 2, 4, 7, 9};

int scale_note(int degree) { return kScale[degree % 7] + 12 * (degree / 7); }

// Cheap soft limiter (a Padé approximation of tanh, exact at 0, clipped at 3).
float soft_clip(float x) {
    x = std::clamp(x, -3.0f, 3.0f);
    return x * (27.0f + x * x) / (27.0f + 9.0f * x * x);
}

} // namespace

struct TrackSynth::Event {
    std::int64_t start;
    Part part;
    float velocity;   // 0..1, intro gain included
    float freq;       // Hz (pitched parts)
    float duration;   // seconds (held parts)
    float pan;        // 0 left .. 1 right
    std::uint64_t seed;
};

struct TrackSynth::Voice {
    Event e;
    std::int64_t age = 0, length = 0; // samples played / to play
    double phase = 0;
    float sweep = 1, env1 = 1, env2 = 1, lp = 0, hp_in = 0, hp_out = 0, hp2_in = 0, hp2_out = 0;
    float rot_c[3] = {1, 1, 1}, rot_s[3] = {0, 0, 0}; // phasors of the harmonics
    std::uint64_t rng = 0;
};

TrackSynth::TrackSynth(const TrackSpec& spec) : spec_(spec), noise_state_(spec.seed * 0x9E3779B97F4A7C15ull + 1) {
    spec_.channels = std::clamp(spec_.channels, 1, 2);
    spec_.sample_rate = std::max(spec_.sample_rate, 8000);
    schedule();
    left_.resize(kBlock);
    right_.resize(kBlock);
    voices_.reserve(64);
}

// The section playing in each bar (one built from `groove` when the spec
// has no sections, as many bars as fit its length).
static std::vector<Section> sections_by_bar(const TrackSpec& spec, double bar) {
    int bars = std::max(1, int((spec.seconds - spec.first_beat_s - kTailSeconds) / bar));
    if (!spec.sections.empty()) {
        bars = 0;
        for (const Section& s : spec.sections) bars += s.bars;
    }
    std::vector<Section> bar_section(static_cast<std::size_t>(bars));
    std::size_t b = 0;
    for (const Section& s : spec.sections)
        for (int i = 0; i < s.bars; ++i) bar_section[b++] = s;
    if (spec.sections.empty())
        for (Section& s : bar_section) s.groove = spec.groove;
    return bar_section;
}

TrackSynth::~TrackSynth() = default;

void TrackSynth::schedule() {
    const double beat = 60.0 / spec_.bpm;
    const double bar = 4 * beat;
    const std::vector<Section> bar_section = sections_by_bar(spec_, bar);
    const int bars = int(bar_section.size());
    const double rate = spec_.sample_rate;
    for (int k = 0; k < bars * 4; ++k) beats_.push_back(spec_.first_beat_s + k * beat);
    total_frames_ = std::int64_t((spec_.first_beat_s + bars * bar + kTailSeconds) * rate);
    // (The final downbeat after the last bar is added below, with its notes.)

    Rng rng(spec_.seed);
    const int key = 45 + int(rng.below(8)); // A2..E3
    const int* progression = kProgressions[rng.below(4)];
    // Bass notes per pattern step are fixed per track (a riff that repeats):
    // root, fifth or octave.
    const std::size_t bass_len = 64; // (a multiple of every pattern's length)
    std::vector<int> bass_interval(bass_len);
    for (std::size_t i = 0; i < bass_len; ++i) {
        const std::uint32_t r = rng.below(8);
        bass_interval[i] = i % 16 == 0 ? 0 : r < 5 ? 0 : r < 7 ? 7 : 12;
    }
    const std::int64_t steps = std::int64_t(bars) * 16;
    for (std::int64_t g = 0; g < steps; ++g) {
        const std::int64_t beat_index = g / 4;
        const Section& section = bar_section[std::size_t(g / 16)];
        const Groove& groove = section.groove;
        const std::string& chord_pattern = groove.chords;
        const bool intro = beat_index < spec_.intro_beats;
        const float level = float(db_to_gain(section.gain_db + (intro ? spec_.intro_db : 0.0)));
        const double t_grid = spec_.first_beat_s + (double(beat_index) + swung_offset(int(g % 4), spec_.swing)) * beat;
        const int bar_index = int(g / 16);
        // A chord or bass note in the last eighth of a bar anticipates the next
        // bar's chord (the "push" of pop and funk).
        const int chord_bar = g % 16 >= 14 ? bar_index + 1 : bar_index;
        const int degree = progression[chord_bar % 4];
        auto add = [&](Part part, int velocity, double freq, double duration, double pan) {
            if (velocity == 0) return;
            const double jitter = spec_.humanize_ms * 1e-3 * (2.0 * rng.uniform_double() - 1.0);
            const double t = std::max(0.0, t_grid + jitter);
            const float vel = level * float(velocity) / 9.0f * rng.uniform(0.92f, 1.0f);
            events_.push_back({std::int64_t(t * rate), part, vel, float(freq), float(duration), float(pan), rng.next_u64()});
        };
        if (!(intro && spec_.intro_without_drums) && section.drums) {
            add(Part::Kick, step_velocity(groove.kick, g), 0, 0, 0.5);
            add(Part::Snare, step_velocity(groove.snare, g), 0, 0, 0.45);
        }
        add(Part::ClosedHat, step_velocity(groove.closed_hat, g), 0, 0, 0.65);
        add(Part::OpenHat, step_velocity(groove.open_hat, g), 0, 0, 0.65);
        if (int v = step_velocity(groove.bass, g)) {
            const int root = key - 12 + scale_note(degree);
            const double len = beat * 0.45;
            add(Part::Bass, v, midi_hz(root + bass_interval[std::size_t(g) % bass_len]), len, 0.5);
        }
        if (int v = step_velocity(chord_pattern, g)) {
            // Held until the next stab of the pattern (at most a bar).
            std::int64_t next = g + 1;
            while (next < g + 16 && step_velocity(chord_pattern, next) == 0) ++next;
            const double len = double(next - g) * beat / 4 * 0.9;
            for (int i = 0; i < 3; ++i) {
                const int note = key + 12 + scale_note(degree + 2 * i);
                add(Part::Chord, v, midi_hz(note), len, 0.25 + 0.25 * i);
            }
        }
        if (int v = step_velocity(groove.lead, g)) {
            const int note = key + 24 + kPentatonic[rng.below(5)] + 12 * int(rng.below(2));
            add(Part::Lead, v, midi_hz(note), 0, 0.7);
        }
    }
    // The ending: everything on the next downbeat, left to ring.
    const double end = spec_.first_beat_s + bars * bar;
    beats_.push_back(end);
    auto final_hit = [&](Part part, float velocity, double freq, double duration, double pan) {
        events_.push_back({std::int64_t(end * rate), part, velocity, float(freq), float(duration), float(pan), rng.next_u64()});
    };
    final_hit(Part::Kick, 1.0f, 0, 0, 0.5);
    final_hit(Part::OpenHat, 0.8f, 0, 0, 0.65);
    final_hit(Part::Bass, 0.8f, midi_hz(key - 12), 0.8, 0.5);
    for (int i = 0; i < 3; ++i) final_hit(Part::Chord, 0.7f, midi_hz(key + 12 + scale_note(2 * i)), 1.0, 0.25 + 0.25 * i);
    std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.start < b.start; });
}

void TrackSynth::start_voice(const Event& e) {
    Voice v;
    v.e = e;
    v.rng = e.seed | 1;
    const double rate = spec_.sample_rate;
    double seconds = 0.5;
    switch (e.part) {
    case Part::Kick: seconds = 0.6; break;
    case Part::Snare: seconds = 0.35; break;
    case Part::ClosedHat: seconds = 0.12; break;
    case Part::OpenHat: seconds = 0.5; break;
    case Part::Bass: seconds = e.duration + 0.05; break;
    case Part::Chord: seconds = e.duration + 0.2; break;
    case Part::Lead: seconds = 0.8; break;
    }
    v.length = std::int64_t(seconds * rate);
    voices_.push_back(v);
}

namespace {

// Per-sample factors of an exponential decay and of a one-pole filter.
float decay_factor(float rate, float seconds) { return std::exp(-1.0f / (seconds * rate)); }
float pole_factor(float rate, float hz) { return std::exp(-6.2831853f * hz / rate); }

// A sawtooth through a low-pass whose cutoff falls after the attack (the
// "pluck" of a synth bass). A template, as TrackSynth::Voice is private.
template <class V, class Out>
void render_bass(V& v, int n, float rate, Out out) {
    const float k_cut = decay_factor(rate, 0.06f), hold = v.e.duration;
    float& cut_env = v.env1;
    for (int i = 0; i < n; ++i, ++v.age) {
        const float t = float(v.age) / rate;
        v.phase += v.e.freq / rate;
        v.phase -= std::floor(v.phase);
        const float a = pole_factor(rate, 250.0f + 900.0f * cut_env);
        v.lp = a * v.lp + (1.0f - a) * float(2.0 * v.phase - 1.0);
        const float attack = std::min(1.0f, t / 0.005f);
        const float release = std::clamp((hold + 0.05f - t) / 0.05f, 0.0f, 1.0f);
        out(i, 0.5f * attack * release * v.lp);
        cut_env *= k_cut;
    }
}

// Chords and leads: three harmonics as rotating phasors, one complex
// multiply per harmonic and sample instead of a sin.
template <class V, class Out>
void render_harmonics(V& v, int n, float rate, Out out) {
    static const float weights[3] = {1.0f, 0.35f, 0.15f};
    float cr[3], sr[3];
    for (int h = 0; h < 3; ++h) {
        const double w = kTwoPi * v.e.freq * (h + 1) / rate;
        cr[h] = float(std::cos(w));
        sr[h] = float(std::sin(w));
    }
    const bool chord = v.e.part == Part::Chord;
    const float k = chord ? decay_factor(rate, 0.3f) : decay_factor(rate, 0.22f), hold = v.e.duration;
    float& env = v.env1;
    for (int i = 0; i < n; ++i, ++v.age) {
        const float t = float(v.age) / rate;
        float sum = 0;
        for (int h = 0; h < 3; ++h) {
            const float c = v.rot_c[h] * cr[h] - v.rot_s[h] * sr[h];
            v.rot_s[h] = v.rot_s[h] * cr[h] + v.rot_c[h] * sr[h];
            v.rot_c[h] = c;
            sum += weights[h] * v.rot_s[h];
        }
        float amp;
        if (chord) { // soft attack, held, released: a pad-like stab
            const float attack = std::min(1.0f, t / 0.03f);
            const float release = std::clamp((hold + 0.2f - t) / 0.2f, 0.0f, 1.0f);
            amp = 0.22f * attack * release * (0.7f + 0.3f * env);
        } else { // plucked: fast attack, exponential decay
            amp = 0.3f * std::min(1.0f, t / 0.002f) * env;
        }
        out(i, amp * sum);
        env *= k;
        // Rounding drifts the phasors' magnitude: renormalise every 512
        // samples of the voice's life (not per block, so the output does
        // not depend on how the caller cuts the track into blocks).
        if ((v.age & 511) == 511)
            for (int h = 0; h < 3; ++h) {
                const float m = std::sqrt(v.rot_c[h] * v.rot_c[h] + v.rot_s[h] * v.rot_s[h]);
                v.rot_c[h] /= m;
                v.rot_s[h] /= m;
            }
    }
}

} // namespace

void TrackSynth::render_voice(Voice& v, float* left, float* right, int frames) {
    const float rate = float(spec_.sample_rate);
    const int n = int(std::min<std::int64_t>(frames, v.length - v.age));
    if (n <= 0) return;
    auto noise = [&v]() { // xorshift64, uniform in [-1, 1)
        v.rng ^= v.rng << 13;
        v.rng ^= v.rng >> 7;
        v.rng ^= v.rng << 17;
        return float(v.rng >> 40) * (2.0f / 16777216.0f) - 1.0f;
    };
    // Per-sample factors of exponential decays and one-pole filters.
    auto decay = [rate](float seconds) { return std::exp(-1.0f / (seconds * rate)); };
    auto pole = [rate](float hz) { return std::exp(-6.2831853f * hz / rate); };
    // Envelopes are exponentials advanced by one multiplication a sample,
    // kept in the voice (env1, env2) so the output does not depend on how
    // the track is cut into blocks.
    const float gain_l = v.e.velocity * std::cos(v.e.pan * 1.5707963f);
    const float gain_r = v.e.velocity * std::sin(v.e.pan * 1.5707963f);
    auto out = [&](int i, float s) {
        left[i] += s * gain_l;
        right[i] += s * gain_r;
    };
    switch (v.e.part) {
    case Part::Kick: {
        // A sine swept down from ~155 Hz to 45 Hz (the sweep is the "thump"),
        // with a 2 ms click of noise on top.
        const float k_sweep = decay(0.035f), k_body = decay(0.28f), k_click = decay(0.002f);
        float& body = v.env1;
        float& click = v.env2;
        for (int i = 0; i < n; ++i, ++v.age) {
            v.sweep *= k_sweep;
            v.phase += kTwoPi * (45.0 + 110.0 * v.sweep) / rate;
            const float attack = std::min(1.0f, float(v.age) * 1000.0f / rate);
            out(i, 0.95f * attack * body * float(std::sin(v.phase)) + 0.25f * click * noise());
            body *= k_body;
            click *= k_click;
        }
        break;
    }
    case Part::Snare: {
        // A 185 Hz drum tone and high-passed noise (the snares), decaying apart.
        const float k_tone = decay(0.07f), k_noise = decay(0.13f), a = pole(1600.0f);
        float& tone = v.env1;
        float& hiss = v.env2;
        for (int i = 0; i < n; ++i, ++v.age) {
            const float x = noise();
            v.hp_out = a * (v.hp_out + x - v.hp_in);
            v.hp_in = x;
            v.phase += kTwoPi * 185.0 / rate;
            out(i, 0.4f * tone * float(std::sin(v.phase)) + 0.55f * hiss * v.hp_out);
            tone *= k_tone;
            hiss *= k_noise;
        }
        break;
    }
    case Part::ClosedHat:
    case Part::OpenHat: {
        // White noise through two one-pole high-passes at ~6 kHz: cymbal hiss.
        const float tau = v.e.part == Part::ClosedHat ? 0.03f : 0.2f;
        const float k = decay(tau), a = pole(6000.0f);
        float& env = v.env1;
        for (int i = 0; i < n; ++i, ++v.age) {
            const float x = noise();
            v.hp_out = a * (v.hp_out + x - v.hp_in);
            v.hp_in = x;
            v.hp2_out = a * (v.hp2_out + v.hp_out - v.hp2_in);
            v.hp2_in = v.hp_out;
            out(i, 0.9f * env * v.hp2_out);
            env *= k;
        }
        break;
    }
    case Part::Bass: render_bass(v, n, rate, out); break;
    case Part::Chord:
    case Part::Lead: render_harmonics(v, n, rate, out); break;
    }
}

int TrackSynth::render(float* out, int frames) {
    int written = 0;
    const float master = float(db_to_gain(spec_.gain_db));
    const float noise_gain = float(db_to_gain(spec_.noise_db) * 1.7320508); // uniform noise: rms = 1/sqrt(3)
    while (written < frames && position_ < total_frames_) {
        const int n = int(std::min<std::int64_t>({kBlock, frames - written, total_frames_ - position_}));
        std::fill(left_.begin(), left_.begin() + n, 0.0f);
        std::fill(right_.begin(), right_.begin() + n, 0.0f);
        const std::int64_t block_end = position_ + n;
        while (next_event_ < events_.size() && events_[next_event_].start < block_end) start_voice(events_[next_event_++]);
        // Every voice from its exact first sample, always in the order they
        // started: the sums, and so the output, are the same however the
        // caller cuts the track into blocks.
        for (Voice& v : voices_) {
            const int offset = int(std::max<std::int64_t>(0, v.e.start - position_));
            render_voice(v, left_.data() + offset, right_.data() + offset, n - offset);
        }
        voices_.erase(std::remove_if(voices_.begin(), voices_.end(), [](const Voice& v) { return v.age >= v.length; }),
                      voices_.end());
        for (int i = 0; i < n; ++i) {
            float l = left_[i], r = right_[i];
            if (spec_.noise_db > -200) {
                noise_state_ ^= noise_state_ << 13;
                noise_state_ ^= noise_state_ >> 7;
                noise_state_ ^= noise_state_ << 17;
                const float u = float(noise_state_ >> 40) * (2.0f / 16777216.0f) - 1.0f;
                l += noise_gain * u;
                r += noise_gain * u;
            }
            l = soft_clip(master * l);
            r = soft_clip(master * r);
            if (spec_.channels == 2) {
                out[2 * (written + i)] = l;
                out[2 * (written + i) + 1] = r;
            } else {
                out[written + i] = 0.5f * (l + r);
            }
        }
        written += n;
        position_ += n;
    }
    return written;
}

} // namespace tribbles::synth
