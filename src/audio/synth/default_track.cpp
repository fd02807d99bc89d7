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

    // Groove columns: kick, snare, closed hat, open hat, bass, chords, lead
    // (one character a 16th: '.' a rest, a digit the velocity).
    const Groove verse{"9.....6.9.......9.....6.9...7...", "....9.......9.......9.......9..4", "6.4.6.4.6.4.6.4.", "",
                       "7.5...5.7.5.....7.5...5.7...6.5.", "5.......5.......", ""};
    const Groove chorus{"9...6...9...6...9...6...9..6.7..", verse.snare, "5.3.5.3.5.3.5.3.", "..5...5...5...5.",
                        "8.6.6.7.8.6.6.7.8.6.6.7.8..7.6.6", "6.....6.....6...", "..5..4....5..4....5..4..5...4..."};
    const Groove intro{"", "", "4.2.4.2.4.2.4.2.", "", "6.......6.......", "5...............", ""};
    const Groove breakdown{"8...8...8...8...", "....6.......6...", "", "", "", "6...............", "....4.......4..4"};
    const Groove& outro = verse; // the verse again, quieter (its section's gain)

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
