// The music benchmark: beat accuracy (F-measure +-70 ms) and analysis time
// per synthesised test track, the same on random grooves, decoding and
// analysis time per minute of real OGG files, and the peak memory their
// analysis takes (measured in a forked child: its high-water RSS above
// where it started). Optionally aubio's beat tracker on the same tracks for
// comparison. Writes the "music" section of bench.json; reports, never
// asserts (tests do that).
#pragma once
#include <string>
#include <vector>

#include "core/json_writer.h"

namespace tribbles::audio {

struct MusicBenchDesc {
    double track_seconds = 30;           // length of each synthesised test track
    int random_tracks = 40;              // random grooves (0: none)
    std::vector<std::string> ogg_files;  // files to time (and measure memory on)
    bool compare_aubio = true;           // if `aubio` is on PATH
    std::string work_dir = "/tmp";       // for aubio's WAV files
};

struct BenchTrack {
    std::string name, trap;
    double true_bpm = 0, found_bpm = 0, f = 0, precision = 0, recall = 0;
    double audio_s = 0, analysis_s = 0; // analysis of PCM (no decoding)
    double aubio_f = -1;                // -1: not run
};

struct BenchFile {
    std::string path;
    double audio_s = 0, decode_s = 0, total_s = 0; // decode only; decode + analysis
    double total_cpu_s = 0;                         // CPU time of decode + analysis, all threads: load does not inflate it
    std::string decoder;                            // libavcodec or stb_vorbis
    double peak_mib = -1;                           // analysis high-water RSS above the start; -1: not measured
    double whole_mib = 0;                           // what decoding it whole as float would take
    int beats = 0;
    double bpm = 0;
};

struct MusicBenchResult {
    std::vector<BenchTrack> tracks;
    double mean_f = 0, min_f = 0, aubio_mean_f = -1, aubio_min_f = -1, aubio_max_f = -1;
    double analysis_ms_per_minute = 0; // PCM analysis, all test tracks together
    int random_count = 0, random_below = 0;
    double random_mean_f = 0, random_min_f = 0;
    std::vector<BenchFile> files;
};

MusicBenchResult run_music_bench(const MusicBenchDesc& desc);
void write_music_bench_json(JsonWriter& j, const MusicBenchResult& r); // the members of "music"
std::string music_bench_table(const MusicBenchResult& r);

} // namespace tribbles::audio
