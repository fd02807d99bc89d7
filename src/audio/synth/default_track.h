// "Tribble Groove", the demo's own track: 44 bars at 112 BPM (about 96 s)
// of synthesised drums, bass, chords and a plucked lead, in sections
// (intro without drums, verse, chorus, break, verse, chorus, outro).
// tools/music_generator renders and encodes it into assets/music/.
#pragma once
#include "audio/synth/track_synth.h"

namespace tribbles::synth {

TrackSpec default_track();

} // namespace tribbles::synth
