// tribbles-music-bench: the music benchmark as a table, and its "music"
// section of bench.json in OUT_DIR/music_bench.json. Beyond the default
// track it encodes a 10-minute track (the default track's sections played
// over and over) to measure analysis speed and peak memory on a long file.
// With --corpus DIR it scores the real-music corpus in DIR (made by
// tribbles-music-corpus) too, into the "corpus" member; --corpus-only skips
// the rest.
// Usage: tribbles-music-bench [--out DIR] [--seconds S] [--random N] [--no-aubio] [--no-long]
//                             [--corpus DIR [--corpus-only]]
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "audio/bench/corpus_bench.h"
#include "audio/bench/music_bench.h"
#include "audio/synth/default_track.h"
#include "core/json_writer.h"
#include "ogg_encoder.h"

using namespace tribbles;

static int write_json(const JsonWriter& j, const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f || std::fputs(j.str().c_str(), f) < 0 || std::fclose(f) != 0) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        return 1;
    }
    std::printf("wrote %s\n", path.c_str());
    return 0;
}

int main(int argc, char** argv) {
    audio::MusicBenchDesc desc;
    std::string out = "bench";
    bool long_track = true, corpus_only = false;
    std::string corpus;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc) out = argv[++i];
        else if (a == "--seconds" && i + 1 < argc) desc.track_seconds = std::atof(argv[++i]);
        else if (a == "--random" && i + 1 < argc) desc.random_tracks = std::atoi(argv[++i]);
        else if (a == "--no-aubio") desc.compare_aubio = false;
        else if (a == "--no-long") long_track = false;
        else if (a == "--corpus" && i + 1 < argc) corpus = argv[++i];
        else if (a == "--corpus-only") corpus_only = true;
        else {
            std::fprintf(stderr, "usage: %s [--out DIR] [--seconds S] [--random N] [--no-aubio] [--no-long] [--corpus DIR [--corpus-only]]\n", argv[0]);
            return 2;
        }
    }
    ::mkdir(out.c_str(), 0755);
    desc.work_dir = out;
    JsonWriter j;
    j.begin_object().begin_object("music");
    if (!corpus.empty()) {
        audio::CorpusBenchResult cr;
        std::string error;
        if (!audio::run_corpus_bench(corpus, desc.compare_aubio, &cr, &error)) {
            std::fprintf(stderr, "tribbles-music-bench: %s\n", error.c_str());
            return 1;
        }
        std::fputs(audio::corpus_bench_table(cr).c_str(), stdout);
        j.begin_object("corpus");
        audio::write_corpus_bench_json(j, cr);
        j.end_object();
    }
    if (corpus_only) return write_json(j.end_object().end_object(), out + "/music_bench.json");
    desc.ogg_files.push_back(TRIBBLES_DEFAULT_TRACK);
    if (long_track) {
        synth::TrackSpec spec = synth::default_track();
        const std::vector<synth::Section> once = spec.sections;
        int bars = 0;
        for (const auto& s : once) bars += s.bars;
        while (bars < 280) // 280 bars at 112 BPM: 10 minutes
            for (const auto& s : once)
                if (bars < 280) spec.sections.push_back(s), bars += s.bars;
        synth::TrackSynth synth(spec);
        const std::string path = out + "/ten_minutes.ogg";
        std::string error;
        std::fprintf(stderr, "encoding %s (%.0f s)...\n", path.c_str(), synth.duration_s());
        if (!tools::encode_ogg(synth, path, 0.4f, "Ten minutes of tribbles", &error)) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return 1;
        }
        desc.ogg_files.push_back(path);
    }
    const audio::MusicBenchResult r = audio::run_music_bench(desc);
    std::fputs(audio::music_bench_table(r).c_str(), stdout);
    audio::write_music_bench_json(j, r);
    return write_json(j.end_object().end_object(), out + "/music_bench.json");
}
