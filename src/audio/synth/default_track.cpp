#include "audio/synth/default_track.h"

namespace tribbles::synth {

TrackSpec default_track() {
    TrackSpec t;
    t.name = "tribble_groove";
    t.bpm = 112;
    t.seed = 2007; // the year of the original course project
    t.sample_rate = 44100;
    t.channels = 2;
    t.humanize_ms = 5;
    t.first_beat_s = 0.25;
    t.gain_db = -1;

    Groove verse;
    verse.kick = "9.....6.9.......9.....6.9...7...";
    verse.snare = "....9.......9.......9.......9..4";
    verse.closed_hat = "6.4.6.4.6.4.6.4.";
    verse.bass = "7.5...5.7.5.....7.5...5.7...6.5.";
    verse.chords = "5.......5.......";
    Groove chorus = verse;
    chorus.kick = "9...6...9...6...9...6...9..6.7..";
    chorus.open_hat = "..5...5...5...5.";
    chorus.closed_hat = "5.3.5.3.5.3.5.3.";
    chorus.bass = "8.6.6.7.8.6.6.7.8.6.6.7.8..7.6.6";
    chorus.chords = "6.....6.....6...";
    chorus.lead = "..5..4....5..4....5..4..5...4...";
    Groove intro;
    intro.kick = intro.snare = "";
    intro.closed_hat = "4.2.4.2.4.2.4.2.";
    intro.bass = "6.......6.......";
    intro.chords = "5...............";
    Groove breakdown;
    breakdown.kick = "8...8...8...8...";
    breakdown.snare = "....6.......6...";
    breakdown.closed_hat = "";
    breakdown.bass = "";
    breakdown.chords = "6...............";
    breakdown.lead = "....4.......4..4";
    Groove outro = verse;
    outro.lead = "";

    t.sections = {
        {4, intro, -6, false},
        {8, verse, 0, true},
        {8, chorus, 0, true},
        {4, breakdown, -3, true},
        {8, verse, 0, true},
        {8, chorus, 0, true},
        {4, outro, -4, true},
    };
    return t;
}

} // namespace tribbles::synth
