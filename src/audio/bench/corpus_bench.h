// The real-music half of the music benchmark: every track of a beat corpus
// (a directory written by tribbles-music-corpus: OGG files, their true beats
// and corpus.tsv) analysed as the demo analyses it (decoding included), and
// aubio's beat tracker run on the same files in the same run; both scored as
// MIR scores beat trackers (beat_eval.h). Reports, never asserts.
#pragma once
#include <string>
#include <vector>

#include "audio/analysis/beat_eval.h"
#include "core/json_writer.h"

namespace tribbles::audio {

struct CorpusTrack {
    std::string name, format, package;
    int rows_per_beat = 4;
    double audio_s = 0, analysis_s = 0; // decode + analysis
    double found_bpm = 0;
    BeatEvaluation ours, aubio;
    bool aubio_run = false;
};

// Means over the tracks; tempo accuracies as shares of the tracks.
struct CorpusMeans {
    double f = 0, f_allowed = 0, cmlt = 0, amlt = 0, p_score = 0, tempo_annotated = 0, tempo_allowed = 0;
};

struct CorpusBenchResult {
    std::string dir;
    std::vector<CorpusTrack> tracks;
    CorpusMeans ours, aubio;
    bool aubio_run = false;
    int packages = 0;
    double times_real_time = 0; // all audio over all decode + analysis time
};

// False with *error when the corpus cannot be read.
bool run_corpus_bench(const std::string& dir, bool compare_aubio, CorpusBenchResult* result, std::string* error);
void write_corpus_bench_json(JsonWriter& j, const CorpusBenchResult& r); // the members of "corpus"
std::string corpus_bench_table(const CorpusBenchResult& r);

} // namespace tribbles::audio
