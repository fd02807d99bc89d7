#include "audio/synth/test_tracks.h"

#include "core/rng.h"

namespace tribbles::synth {

std::vector<TestTrack> beat_test_tracks(double seconds) {
    std::vector<TestTrack> t;
    // A track's groove is its patterns, one character a 16th ('.' a rest, a
    // digit the velocity); `vary` changes what else sets it apart.
    auto add = [&](const char* name, double bpm, const char* trap, Groove g, void (*vary)(TrackSpec&) = nullptr) {
        TrackSpec s;
        s.name = name;
        s.bpm = bpm;
        s.seconds = seconds;
        s.groove = std::move(g);
        s.seed = 1000 + t.size();
        if (vary) vary(s);
        t.push_back({s, trap});
    };
    // Groove columns: kick, snare, closed hat, open hat, bass, chords, lead.
    add("rock_120", 120, "plain rock beat (sanity)",
        {"9.....6.9.......", "....9.......9...", "6.4.6.4.6.4.6.4.", "", "7.5.....7.5.....", "5.......5.......", ""});
    // 70 BPM, busy 16th hats and bass: a double-tempo trap
    add("slow_sixteenths_70", 70, "16th hats pull towards 140 BPM",
        {"9.........6.....", "....9.......9...", "6363636363636363", "", "7.....5.7.....5.", "4...............", ""});
    // 90 BPM, bass on every eighth
    add("eighth_bass_90", 90, "even eighth-note bass pulls towards 180 BPM",
        {"9.......8.......", "....9.......9...", "5.5.5.5.5.5.5.5.", "", "7.7.7.7.7.7.7.7.", "4.......4.......", ""});
    // 180 BPM punk: a kick on every beat
    add("punk_180", 180, "fast tempo: a slow-tempo prior halves it",
        {"9...7...9...7...", "....9.......9...", "5...5...5...5...", "", "7...7...7...7...", "5...............", ""});
    // 128 BPM house: four to the floor, off-beat open hats and bass
    add("offbeat_house_128", 128, "off-beat hats and bass: trackers lock onto the off-beat",
        {"9...9...9...9...", "....7.......7...", "", "..8...8...8...8.", "..7...7...7...7.", "......5.......5.", ""});
    // 96 BPM funk: syncopated kick, ghost notes, 16th hats
    add("syncopated_funk_96", 96, "syncopated kick and bass, ghost notes",
        {"9..6..7...6.7...", "....9..3.3..9..3", "4343434343434343", "", "8..6..5.8..6.5..", "..5...5...5..5..",
         "..4..4....4..4.."});
    add("swing_100", 100, "triplet swing: the off-beats sit at 2/3 of the beat",
        {"8.......7.......", "....8.......8...", "6.3.6.3.6.3.6.3.", "", "7...6...7...6...", "..4...4...4...4.", ""},
        [](TrackSpec& s) { s.swing = 1.0 / 6.0; });
    add("noisy_110", 110, "white noise at -16 dBFS over the music",
        {"9.......9.......", "....9.......9...", "5.5.5.5.5.5.5.5.", "", "7...7.5.7...7.5.", "5.......5.......", ""},
        [](TrackSpec& s) { s.noise_db = -16; });
    add("quiet_intro_140", 140, "16 beats at -30 dB without drums before the band",
        {"9.....7.9.......", "....9.......9...", "5.5.5.5.5.5.5.5.", "", "7.....6.7.......", "5.......5.......", ""},
        [](TrackSpec& s) { s.intro_beats = 16; s.intro_db = -30; s.intro_without_drums = true; });
    add("mono_22k_160", 160, "mono, 22050 Hz, eighth-note bass at a fast tempo",
        {"9...9...9...9..6", "....9.......9...", "4.4.4.4.4.4.4.4.", "", "7.5.7.5.7.5.7.5.", "5...............", ""},
        [](TrackSpec& s) { s.sample_rate = 22050; s.channels = 1; });
    add("shuffle_48k_150", 150, "48 kHz, swing at a fast tempo, syncopated chords",
        {"9.......9.......", "....9.......9...", "5.3.5.3.5.3.5.3.", "", "7.6.7.6.7.6.7.6.", "..5.....5...5...", ""},
        [](TrackSpec& s) { s.sample_rate = 48000; s.swing = 1.0 / 6.0; });
    // 76 BPM: pads and a sparse kick, noise, loose timing
    add("loose_76", 76, "slow, humanised by 15 ms, noise, syncopated lead",
        {"9.......7.......", "....8.......8...", "4.4.4.4.4.4.4.4.", "", "7.......6...5...", "5...............",
         "...4..4....4..4."},
        [](TrackSpec& s) { s.humanize_ms = 15; s.noise_db = -24; s.sample_rate = 32000; });
    return t;
}

std::vector<TestTrack> random_test_tracks(int count, std::uint64_t seed, double seconds) {
    static const char* const kicks[] = {"9.......9.......", "9...9...9...9...", "9.....6.9.......", "9..6..7...6.7...",
                                        "9.........6.....", "9.......7.5.....", "9..9......9....."};
    static const char* const snares[] = {"....9.......9...", "....9.......9..3", "....9..3.3..9...", "....8.......8.4."};
    static const char* const hats[] = {"6.4.6.4.6.4.6.4.", "6363636363636363", "..8...8...8...8.", "5...5...5...5...", "",
                                       "5.5.5.5.5.5.5.5."};
    static const char* const basses[] = {"7.5.....7.5.....", "7.7.7.7.7.7.7.7.", "..7...7...7...7.",
                                         "8..6..5.8..6.5..", "7...7...7...7...", "7.....6.7......."};
    static const char* const chords[] = {"5...............", "..5...5...5...5.", "5.......5.......", "..5.....5...5...", ""};
    static const char* const leads[] = {"", "", "..4..4....4..4..", "...4..4....4..4."};
    static const int rates[] = {22050, 32000, 44100, 48000};
    Rng rng(seed);
    std::vector<TestTrack> t;
    for (int i = 0; i < count; ++i) {
        TrackSpec s;
        s.name = "random_" + std::to_string(i);
        s.bpm = 70 + 110 * rng.uniform_double();
        s.seconds = seconds;
        s.seed = seed * 1000 + std::uint64_t(i);
        s.groove.kick = kicks[rng.below(7)];
        s.groove.snare = snares[rng.below(4)];
        const std::string h = hats[rng.below(6)];
        if (h.size() > 2 && h[2] == '8') s.groove.open_hat = h, s.groove.closed_hat = "";
        else s.groove.closed_hat = h;
        s.groove.bass = basses[rng.below(6)];
        s.groove.chords = chords[rng.below(5)];
        s.groove.lead = leads[rng.below(4)];
        s.swing = rng.below(3) == 0 ? 1.0 / 6.0 : 0.0;
        s.noise_db = rng.below(3) == 0 ? -30 + 14 * rng.uniform_double() : -300;
        if (rng.below(4) == 0) {
            s.intro_beats = 8 + 4 * int(rng.below(3));
            s.intro_db = -30 + 20 * rng.uniform_double();
            s.intro_without_drums = rng.below(2) != 0;
        }
        s.humanize_ms = 2 + 13 * rng.uniform_double();
        s.sample_rate = rates[rng.below(4)];
        s.channels = 1 + int(rng.below(2));
        t.push_back({s, "random groove"});
    }
    return t;
}

} // namespace tribbles::synth
