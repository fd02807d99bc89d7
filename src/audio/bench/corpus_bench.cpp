#include "audio/bench/corpus_bench.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "audio/bench/aubio_peer.h"
#include "audio/track_analysis.h"

namespace tribbles::audio {
namespace {

std::vector<double> read_times(const std::string& path) {
    std::vector<double> v;
    std::ifstream in(path);
    double t;
    while (in >> t) v.push_back(t);
    return v;
}

double bpm_of(const std::vector<double>& beats) {
    std::vector<double> d;
    for (std::size_t i = 1; i < beats.size(); ++i) d.push_back(beats[i] - beats[i - 1]);
    if (d.empty()) return 0;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    return 60.0 / d[d.size() / 2];
}

void add_to(CorpusMeans& m, const BeatEvaluation& e, double n) {
    m.f += e.f / n;
    m.f_allowed += e.f_allowed / n;
    m.cmlt += e.cmlt / n;
    m.amlt += e.amlt / n;
    m.p_score += e.p_score / n;
    m.tempo_annotated += (e.tempo_annotated ? 1.0 : 0.0) / n;
    m.tempo_allowed += (e.tempo_allowed ? 1.0 : 0.0) / n;
}

void write_evaluation(JsonWriter& j, const char* key, const BeatEvaluation& e) {
    j.begin_object(key).value("f", e.f).value("f_allowed", e.f_allowed).value("cmlt", e.cmlt).value("amlt", e.amlt);
    j.value("p_score", e.p_score).value("tempo_annotated", e.tempo_annotated).value("tempo_allowed", e.tempo_allowed);
    j.end_object();
}

void write_means(JsonWriter& j, const char* key, const CorpusMeans& m) {
    j.begin_object(key).value("mean_f", m.f).value("mean_f_allowed", m.f_allowed).value("mean_cmlt", m.cmlt);
    j.value("mean_amlt", m.amlt).value("mean_p_score", m.p_score).value("tempo_acc1", m.tempo_annotated);
    j.value("tempo_acc2", m.tempo_allowed).end_object();
}

const char* tempo_mark(const BeatEvaluation& e) { return e.tempo_annotated ? "=" : e.tempo_allowed ? "~" : "x"; }

} // namespace

bool run_corpus_bench(const std::string& dir, bool compare_aubio, CorpusBenchResult* r, std::string* error) {
    std::ifstream tsv(dir + "/corpus.tsv");
    if (!tsv) {
        *error = "cannot read " + dir + "/corpus.tsv (tribbles-music-corpus makes it)";
        return false;
    }
    r->dir = dir;
    r->aubio_run = compare_aubio && have_aubio();
    std::set<std::string> packages;
    double audio = 0, analysis = 0;
    std::string line;
    while (std::getline(tsv, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string s; std::getline(fields, s, '\t');) f.push_back(s);
        if (f.size() < 6) continue;
        CorpusTrack t;
        t.name = f[0];
        t.package = f[2];
        t.format = f[4];
        t.rows_per_beat = std::atoi(f[5].c_str());
        const std::string ogg = dir + "/" + f[1];
        const std::vector<double> truth = read_times(dir + "/" + t.name + ".beats.txt");
        BeatTrack track;
        AnalysisReport report;
        if (!analyze_file(ogg, &track, &report, error)) return false;
        t.audio_s = track.duration_s;
        t.analysis_s = report.seconds;
        t.found_bpm = track.bpm;
        t.ours = evaluate_beats(track.beats, truth, track.bpm);
        if (r->aubio_run) {
            const std::vector<double> beats = aubio_beats(ogg);
            t.aubio = evaluate_beats(beats, truth, bpm_of(beats));
            t.aubio_run = true;
        }
        audio += t.audio_s;
        analysis += t.analysis_s;
        packages.insert(t.package);
        r->tracks.push_back(t);
    }
    if (r->tracks.empty()) {
        *error = dir + "/corpus.tsv lists no tracks";
        return false;
    }
    const double n = double(r->tracks.size());
    for (const CorpusTrack& t : r->tracks) {
        add_to(r->ours, t.ours, n);
        if (r->aubio_run) add_to(r->aubio, t.aubio, n);
    }
    r->packages = int(packages.size());
    r->times_real_time = analysis > 0 ? audio / analysis : 0;
    return true;
}

void write_corpus_bench_json(JsonWriter& j, const CorpusBenchResult& r) {
    j.value("dir", r.dir).value("tracks_count", int(r.tracks.size())).value("packages", r.packages);
    j.value("tolerance_ms", 70).value("skip_s", 5).value("times_real_time", r.times_real_time);
    write_means(j, "ours", r.ours);
    if (r.aubio_run) write_means(j, "aubio", r.aubio);
    j.begin_array("tracks");
    for (const CorpusTrack& t : r.tracks) {
        j.begin_object().value("name", t.name).value("package", t.package).value("format", t.format);
        j.value("rows_per_beat", t.rows_per_beat).value("true_bpm", t.ours.true_bpm).value("found_bpm", t.found_bpm);
        j.value("audio_s", t.audio_s).value("analysis_ms", 1000.0 * t.analysis_s);
        write_evaluation(j, "ours", t.ours);
        if (t.aubio_run) write_evaluation(j, "aubio", t.aubio);
        j.end_object();
    }
    j.end_array();
}

std::string corpus_bench_table(const CorpusBenchResult& r) {
    std::ostringstream o;
    char line[320];
    std::snprintf(line, sizeof line, "%-34s %-12s %3s %6s %6s %5s %5s %5s %5s %5s %2s%s\n", "corpus track", "format", "rpb",
                  "BPM", "found", "F", "F*", "CMLt", "AMLt", "P", "T", r.aubio_run ? " | aubio F    F*  AMLt  T" : "");
    o << line;
    for (const CorpusTrack& t : r.tracks) {
        const BeatEvaluation& e = t.ours;
        std::snprintf(line, sizeof line, "%-34s %-12s %3d %6.1f %6.1f %5.3f %5.3f %5.3f %5.3f %5.3f %2s", t.name.c_str(),
                      t.format.c_str(), t.rows_per_beat, e.true_bpm, t.found_bpm, e.f, e.f_allowed, e.cmlt, e.amlt, e.p_score,
                      tempo_mark(e));
        o << line;
        if (t.aubio_run) {
            std::snprintf(line, sizeof line, " | %7.3f %5.3f %5.3f %2s", t.aubio.f, t.aubio.f_allowed, t.aubio.amlt,
                          tempo_mark(t.aubio));
            o << line;
        }
        o << "\n";
    }
    auto means = [&](const char* who, const CorpusMeans& m) {
        std::snprintf(line, sizeof line,
                      "%-8s mean F %.3f, F* %.3f, CMLt %.3f, AMLt %.3f, P %.3f; tempo %.0f%% annotated, %.0f%% allowed\n", who,
                      m.f, m.f_allowed, m.cmlt, m.amlt, m.p_score, 100 * m.tempo_annotated, 100 * m.tempo_allowed);
        o << line;
    };
    std::snprintf(line, sizeof line, "%zu tracks from %d packages; decode + analysis %.0fx real time\n", r.tracks.size(),
                  r.packages, r.times_real_time);
    o << line;
    means("ours", r.ours);
    if (r.aubio_run) means("aubio", r.aubio);
    o << "F: +-70 ms at the annotated level; F*: best of annotated, double and both half-tempo phases; first 5 s skipped;\n"
         "T: tempo within 4% (=) of the annotated one, of 2, 3, 1/2 or 1/3 of it (~), neither (x)\n";
    return o.str();
}

} // namespace tribbles::audio
