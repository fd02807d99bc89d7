// A small deterministic drum machine with bass and keys: a groove of 16th
// steps (kick, snare, hats, bass, chord stabs, a plucked lead) over a chord
// progression, rendered block by block so memory stays bounded for any
// length. The beat grid it plays on is the ground truth for beat tracking.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tribbles::synth {

// One pattern per part, 16 steps a bar (any multiple of 16 for patterns
// longer than a bar). A digit 1..9 is a hit at that velocity, '.' a rest.
struct Groove {
    std::string kick = "8...............";
    std::string snare = "....8.......8...";
    std::string closed_hat = "5.3.5.3.5.3.5.3.";
    std::string open_hat;
    std::string bass = "7.......5.......";
    std::string chords = "5...............";
    std::string lead; // empty: no lead
};

// A stretch of bars with its own groove and level (intro, verse, break...).
struct Section {
    int bars = 4;
    Groove groove;
    double gain_db = 0;
    bool drums = true; // false: no kick or snare (hats, bass and keys only)
};

struct TrackSpec {
    std::string name = "track";
    double bpm = 120;
    double seconds = 30;          // approximate length; rounded down to whole bars plus a tail
    int sample_rate = 44100;
    int channels = 2;             // 1 or 2
    std::uint64_t seed = 1;
    Groove groove;
    double swing = 0;             // delay of the off-beat eighth in beats (1/6: triplet swing)
    double humanize_ms = 4;       // spread of each note around the grid (the grid stays the truth)
    double noise_db = -300;       // white noise level in dBFS (-300: none)
    int intro_beats = 0;          // beats at the start played quietly ...
    double intro_db = -24;        // ... at this gain
    bool intro_without_drums = false; // the intro has no kick or snare: bass, keys and hats only
    double first_beat_s = 0.2;    // time of the first beat
    double gain_db = 0;           // master gain before the limiter
    // If not empty, the track is these sections in order (their bars make
    // its length; `groove` and `seconds` are not used).
    std::vector<Section> sections;
};

class TrackSynth {
public:
    explicit TrackSynth(const TrackSpec& spec);
    ~TrackSynth();
    TrackSynth(const TrackSynth&) = delete;
    TrackSynth& operator=(const TrackSynth&) = delete;

    // Renders up to `frames` interleaved frames into `out`; returns how many
    // were written (0 at the end).
    int render(float* out, int frames);

    const std::vector<double>& beats() const { return beats_; } // true beat times, seconds
    std::int64_t total_frames() const { return total_frames_; }
    int sample_rate() const { return spec_.sample_rate; }
    int channels() const { return spec_.channels; }
    double duration_s() const { return double(total_frames_) / spec_.sample_rate; }

private:
    struct Event;
    struct Voice;
    void schedule();
    void start_voice(const Event& e);
    void render_voice(Voice& v, float* left, float* right, int frames);

    TrackSpec spec_;
    std::vector<double> beats_;
    std::vector<Event> events_;    // sorted by start frame
    std::vector<Voice> voices_;    // active voices
    std::size_t next_event_ = 0;
    std::int64_t total_frames_ = 0, position_ = 0;
    std::vector<float> left_, right_;
    std::uint64_t noise_state_;
};

} // namespace tribbles::synth
