// Beat analysis is done once per track: its result is kept in a small file
// (~12 bytes a beat) named after the content fingerprint of the OGG file
// (every page's CRC, from the guard's pass) and the analysis version, in
// $TRIBBLES_CACHE_DIR, else $XDG_CACHE_HOME/tribbles, else ~/.cache/tribbles.
// The values are stored bit for bit, so a cached run behaves exactly like a
// fresh one. Anything odd in a cache file (size, version, non-finite or
// unordered values) and it is ignored; failing to write one is not an error.
#pragma once
#include <cstdint>
#include <string>

#include "audio/analysis/beat_track.h"

namespace tribbles::audio {

// Bump when the analysis changes what it yields.
constexpr std::uint32_t kAnalysisVersion = 10; // 2: comb tempo, low-band weighting, tempo-varying grid; 3: ternary penalty, prior at 145 BPM; 4: beats placed on square-root-compressed onsets; 5: quarter-beat phase by the median beat; 6: the stiffer final path from where it agrees with the looser one; 7: a tempo-state path where the held one has lost the music; 8: no beat on the file's last frame for one after the cut; 9: quarter-beat moves and the off-beat by the onsets in their slots (swing); 10: each beat of the tempo-state path costs the mean onset, and it follows a final ritardando

std::string beat_cache_dir(); // empty: nowhere to cache
bool load_cached_beats(const std::string& dir, std::uint64_t fingerprint, BeatTrack* track);
bool store_cached_beats(const std::string& dir, std::uint64_t fingerprint, const BeatTrack& track);

} // namespace tribbles::audio
