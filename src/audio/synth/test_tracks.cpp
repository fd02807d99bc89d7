#include "audio/synth/test_tracks.h"

#include "core/rng.h"

namespace tribbles::synth {

std::vector<TestTrack> beat_test_tracks(double seconds) {
    std::vector<TestTrack> t;
    auto add = [&](const char* name, double bpm, Groove g, const char* trap) -> TrackSpec& {
        TrackSpec s;
        s.name = name;
        s.bpm = bpm;
        s.seconds = seconds;
        s.groove = std::move(g);
        s.seed = 1000 + t.size();
        t.push_back({s, trap});
        return t.back().spec;
    };
    {
        Groove g;
        g.kick = "9.....6.9.......";
        g.snare = "....9.......9...";
        g.closed_hat = "6.4.6.4.6.4.6.4.";
        g.bass = "7.5.....7.5.....";
        g.chords = "5.......5.......";
        add("rock_120", 120, g, "plain rock beat (sanity)");
    }
    {
        Groove g; // 70 BPM, busy 16th hats and bass: a double-tempo trap
        g.kick = "9.........6.....";
        g.snare = "....9.......9...";
        g.closed_hat = "6363636363636363";
        g.bass = "7.....5.7.....5.";
        g.chords = "4...............";
        add("slow_sixteenths_70", 70, g, "16th hats pull towards 140 BPM");
    }
    {
        Groove g; // 90 BPM, bass on every eighth
        g.kick = "9.......8.......";
        g.snare = "....9.......9...";
        g.closed_hat = "5.5.5.5.5.5.5.5.";
        g.bass = "7.7.7.7.7.7.7.7.";
        g.chords = "4.......4.......";
        add("eighth_bass_90", 90, g, "even eighth-note bass pulls towards 180 BPM");
    }
    {
        Groove g; // 180 BPM punk: a kick on every beat
        g.kick = "9...7...9...7...";
        g.snare = "....9.......9...";
        g.closed_hat = "5...5...5...5...";
        g.bass = "7...7...7...7...";
        g.chords = "5...............";
        add("punk_180", 180, g, "fast tempo: a slow-tempo prior halves it");
    }
    {
        Groove g; // 128 BPM house: four to the floor, off-beat open hats and bass
        g.kick = "9...9...9...9...";
        g.snare = "....7.......7...";
        g.closed_hat = "";
        g.open_hat = "..8...8...8...8.";
        g.bass = "..7...7...7...7.";
        g.chords = "......5.......5.";
        add("offbeat_house_128", 128, g, "off-beat hats and bass: trackers lock onto the off-beat");
    }
    {
        Groove g; // 96 BPM funk: syncopated kick, ghost notes, 16th hats
        g.kick = "9..6..7...6.7...";
        g.snare = "....9..3.3..9..3";
        g.closed_hat = "4343434343434343";
        g.bass = "8..6..5.8..6.5..";
        g.chords = "..5...5...5..5..";
        g.lead = "..4..4....4..4..";
        add("syncopated_funk_96", 96, g, "syncopated kick and bass, ghost notes");
    }
    {
        Groove g; // 100 BPM shuffle
        g.kick = "8.......7.......";
        g.snare = "....8.......8...";
        g.closed_hat = "6.3.6.3.6.3.6.3.";
        g.bass = "7...6...7...6...";
        g.chords = "..4...4...4...4.";
        TrackSpec& s = add("swing_100", 100, g, "triplet swing: the off-beats sit at 2/3 of the beat");
        s.swing = 1.0 / 6.0;
    }
    {
        Groove g; // 110 BPM under loud noise
        g.kick = "9.......9.......";
        g.snare = "....9.......9...";
        g.closed_hat = "5.5.5.5.5.5.5.5.";
        g.bass = "7...7.5.7...7.5.";
        g.chords = "5.......5.......";
        TrackSpec& s = add("noisy_110", 110, g, "white noise at -16 dBFS over the music");
        s.noise_db = -16;
    }
    {
        Groove g; // 140 BPM with a long quiet intro without drums
        g.kick = "9.....7.9.......";
        g.snare = "....9.......9...";
        g.closed_hat = "5.5.5.5.5.5.5.5.";
        g.bass = "7.....6.7.......";
        g.chords = "5.......5.......";
        TrackSpec& s = add("quiet_intro_140", 140, g, "16 beats at -30 dB without drums before the band");
        s.intro_beats = 16;
        s.intro_db = -30;
        s.intro_without_drums = true;
    }
    {
        Groove g; // 160 BPM, mono at 22050 Hz
        g.kick = "9...9...9...9..6";
        g.snare = "....9.......9...";
        g.closed_hat = "4.4.4.4.4.4.4.4.";
        g.bass = "7.5.7.5.7.5.7.5.";
        g.chords = "5...............";
        TrackSpec& s = add("mono_22k_160", 160, g, "mono, 22050 Hz, eighth-note bass at a fast tempo");
        s.sample_rate = 22050;
        s.channels = 1;
    }
    {
        Groove g; // 150 BPM shuffle at 48 kHz
        g.kick = "9.......9.......";
        g.snare = "....9.......9...";
        g.closed_hat = "5.3.5.3.5.3.5.3.";
        g.bass = "7.6.7.6.7.6.7.6.";
        g.chords = "..5.....5...5...";
        TrackSpec& s = add("shuffle_48k_150", 150, g, "48 kHz, swing at a fast tempo, syncopated chords");
        s.sample_rate = 48000;
        s.swing = 1.0 / 6.0;
    }
    {
        Groove g; // 76 BPM: pads and a sparse kick, noise, loose timing
        g.kick = "9.......7.......";
        g.snare = "....8.......8...";
        g.closed_hat = "4.4.4.4.4.4.4.4.";
        g.bass = "7.......6...5...";
        g.chords = "5...............";
        g.lead = "...4..4....4..4.";
        TrackSpec& s = add("loose_76", 76, g, "slow, humanised by 15 ms, noise, syncopated lead");
        s.humanize_ms = 15;
        s.noise_db = -24;
        s.sample_rate = 32000;
    }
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
