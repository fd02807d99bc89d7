// Beat analysis of an OGG file, streamed through the decoder once, ahead of
// playback: what `--beats` prints and what the demo samples every frame.
#pragma once
#include <cstdio>
#include <string>

#include "audio/analysis/beat_track.h"

namespace tribbles::audio {

class VorbisReader;

struct AnalysisReport {
    double seconds = 0;        // wall time, decoding included
    int sample_rate = 0, channels = 0;
    bool from_cache = false;
};

// False with one line in *error for a file that cannot be read, is not Ogg
// Vorbis, or is damaged anywhere.
bool analyze_file(const std::string& path, BeatTrack* track, AnalysisReport* report, std::string* error);

// The same on an open reader, which is left at the end of the track. With a
// cache directory, a cached result for this content is used (and the file
// not decoded), or the new result stored.
bool analyze_reader(VorbisReader& reader, const std::string& cache_dir, BeatTrack* track, AnalysisReport* report,
                    std::string* error);

} // namespace tribbles::audio

namespace tribbles::audio {

// `tribbles --beats PATH`: the beat times, seconds with millisecond
// precision, one a line. Returns the exit status: 0, or 1 after one line on
// stderr for an unreadable or damaged file.
int print_beat_times(const std::string& path, const std::string& cache_dir, std::FILE* out);

} // namespace tribbles::audio
