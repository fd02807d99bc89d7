// tribbles-music-corpus: the real-music beat corpus, made from tracker
// modules that Debian packages ship. Each module is rendered with libopenmpt
// and encoded to Ogg Vorbis (as a listener would have the track), and its
// true beats are read from the module's own row timing as it plays: speed
// and tempo changes, pattern breaks, jumps and loops all land where the
// player puts them, so the beats are exact to the rendering block (16
// frames, < 0.4 ms). A beat is a row whose index in its pattern is a multiple
// of the rows per beat: the IT/MPTM row highlight where the module has one,
// else 4, unless the manifest states the level (see tests/audio/music_corpus.txt);
// where a section's beat at that level is faster than 200 BPM (a tempo change
// to double speed), the level there is the first of 8, 16 rows that is not,
// as the manifest's rule does for a whole track.
// A listener taps no beats in silence: rows before the render's first audible
// block and after its last (peak below kSilence) are not annotated.
//
// Usage: tribbles-music-corpus MANIFEST OUT_DIR
// Writes OUT_DIR/<name>.ogg, OUT_DIR/<name>.beats.txt and OUT_DIR/corpus.tsv
// (one line a track: name, file, package, module, format, rows per beat,
// BPM, seconds, tempo changes, where the level came from, beat rows dropped
// in leading and trailing silence).
#include <sys/stat.h>

#include <libopenmpt/libopenmpt.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ogg_encoder.h"

using namespace tribbles;

namespace {

constexpr float kQuality = 0.4f;  // ~128 kbit/s stereo at 44.1 kHz, as the default track
constexpr int kBlock = 16;        // frames per render call: the resolution of the row times
constexpr double kMaxSeconds = 60; // the song's end or its first loop, at most this
constexpr float kSilence = 0.001f; // -60 dBFS: a block whose peak is below this is silent
constexpr double kFastestBeat = 60.0 / 200; // seconds: listeners do not tap faster than 200 BPM
constexpr int kMaxRowsPerBeat = 16;

// The three formats the corpus comes in, one after the other by track.
struct Format {
    int rate, channels;
    const char* name;
};
constexpr Format kFormats[] = {{44100, 2, "44.1k stereo"}, {48000, 2, "48k stereo"}, {22050, 1, "22.05k mono"}};

struct Entry {
    std::string package, module;
    int rows_per_beat = 0; // 0: the module's highlight, else 4
};

// A row as the player reached it.
struct Row {
    double time;
    int index; // in its pattern
};

struct Rendered {
    std::vector<double> beats;
    double seconds = 0, bpm = 0;
    int tempo_changes = 0, rows_per_beat = 4, silent_beats = 0;
    std::string level_from;
};

// The largest magnitude among the block's samples.
float block_peak(const std::vector<float>& left, const std::vector<float>& right, std::size_t n, int channels) {
    float peak = 0;
    for (std::size_t i = 0; i < n; ++i) {
        peak = std::max(peak, std::fabs(left[i]));
        if (channels == 2) peak = std::max(peak, std::fabs(right[i]));
    }
    return peak;
}

// The beat interval (seconds) at `level` rows a beat from row i on (the last
// rows: up to them).
double beat_seconds(const std::vector<Row>& rows, std::size_t i, int level) {
    const std::size_t a = i + std::size_t(level) < rows.size() ? i : i - std::min<std::size_t>(i, std::size_t(level));
    const std::size_t b = std::min(rows.size() - 1, a + std::size_t(level));
    return b > a ? (rows[b].time - rows[a].time) * level / double(b - a) : 1.0;
}

// The beat rows: multiples of rows_per_beat, or of the first of its doublings
// whose beat is not faster than kFastestBeat where the music plays that fast.
std::vector<double> beat_rows(const std::vector<Row>& rows, int rows_per_beat) {
    std::vector<double> beats;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].index % rows_per_beat != 0) continue;
        int level = rows_per_beat;
        while (level < kMaxRowsPerBeat && beat_seconds(rows, i, level) < kFastestBeat) level *= 2;
        if (rows[i].index % level == 0) beats.push_back(rows[i].time);
    }
    return beats;
}

// Drops the beats before `first` and after `last` (seconds): the render is
// silent there.
void drop_silent_beats(double first, double last, Rendered* r) {
    const std::size_t before = r->beats.size();
    r->beats.erase(std::remove_if(r->beats.begin(), r->beats.end(), [&](double t) { return t < first || t > last; }),
                   r->beats.end());
    r->silent_beats = int(before - r->beats.size());
}

std::vector<Entry> read_manifest(const std::string& path, std::string* error) {
    std::vector<Entry> out;
    std::ifstream in(path);
    if (!in) {
        *error = "cannot read " + path;
        return out;
    }
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        Entry e;
        if (!(fields >> e.package >> e.module)) continue;
        fields >> e.rows_per_beat;
        out.push_back(e);
    }
    return out;
}

std::vector<char> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The IT (and MPTM, which extends IT) header stores the tracker's row
// highlight: rows per beat at 0x1E, rows per measure at 0x1F.
int it_rows_per_beat(const std::vector<char>& data) {
    if (data.size() < 0x20 || std::string(data.data(), 4) != "IMPM") return 0;
    return static_cast<unsigned char>(data[0x1E]);
}

std::string name_of(const Entry& e) {
    std::string stem = e.module.substr(e.module.find_last_of('/') + 1);
    stem = stem.substr(0, stem.find_last_of('.'));
    std::transform(stem.begin(), stem.end(), stem.begin(), [](unsigned char c) { return std::tolower(c); });
    std::string package = e.package.substr(0, e.package.find("-data"));
    return package + "-" + stem;
}

// Renders the module into `writer`, noting the time each beat row starts.
bool render(openmpt_module* mod, const Format& fmt, int rows_per_beat, tools::OggWriter& writer, Rendered* r) {
    std::vector<float> left(kBlock), right(kBlock);
    const float* planes[2] = {left.data(), right.data()};
    const auto max_frames = std::int64_t(kMaxSeconds * fmt.rate);
    std::int64_t frame = 0;
    int last_row = -1, last_order = -1, last_speed = -1, last_tempo = -1;
    double first_sound = -1, last_sound = -1; // the first audible block's start, the last one's end (seconds)
    std::vector<Row> rows;
    bool ok = true;
    while (frame < max_frames) {
        const std::size_t n = fmt.channels == 2
                                  ? openmpt_module_read_float_stereo(mod, fmt.rate, kBlock, left.data(), right.data())
                                  : openmpt_module_read_float_mono(mod, fmt.rate, kBlock, left.data());
        if (n == 0) break; // the song's end (libopenmpt stops at the first loop back)
        if (block_peak(left, right, n, fmt.channels) >= kSilence) {
            if (first_sound < 0) first_sound = double(frame) / fmt.rate;
            last_sound = double(frame + std::int64_t(n)) / fmt.rate;
        }
        // The row the player is on after this block started inside it: its
        // time is the block's middle (the error is below half a block).
        const int row = openmpt_module_get_current_row(mod), order = openmpt_module_get_current_order(mod);
        if (row != last_row || order != last_order) {
            rows.push_back({(double(frame) + 0.5 * double(n)) / fmt.rate, row});
            last_row = row;
            last_order = order;
            const int speed = openmpt_module_get_current_speed(mod), tempo = openmpt_module_get_current_tempo(mod);
            if (last_speed >= 0 && (speed != last_speed || tempo != last_tempo)) ++r->tempo_changes;
            last_speed = speed;
            last_tempo = tempo;
        }
        ok = ok && writer.write(planes, int(n));
        frame += std::int64_t(n);
    }
    r->seconds = double(frame) / fmt.rate;
    r->beats = beat_rows(rows, rows_per_beat);
    drop_silent_beats(first_sound, last_sound, r);
    std::vector<double> d;
    for (std::size_t i = 1; i < r->beats.size(); ++i) d.push_back(r->beats[i] - r->beats[i - 1]);
    if (!d.empty()) {
        std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
        r->bpm = 60.0 / d[d.size() / 2];
    }
    return ok;
}

bool make_track(const Entry& e, const Format& fmt, const std::string& out_dir, const std::string& name, Rendered* r,
                std::string* error) {
    const std::vector<char> data = read_file(e.module);
    if (data.empty()) {
        *error = e.module + " not found (package " + e.package + ": scripts/install-deps.sh --test installs it)";
        return false;
    }
    int err = 0;
    const char* message = nullptr;
    openmpt_module* mod =
        openmpt_module_create_from_memory2(data.data(), data.size(), nullptr, nullptr, nullptr, nullptr, &err, &message, nullptr);
    if (!mod) {
        *error = e.module + ": libopenmpt cannot read it";
        return false;
    }
    openmpt_module_set_repeat_count(mod, 0);
    const int highlight = it_rows_per_beat(data);
    r->rows_per_beat = e.rows_per_beat > 0 ? e.rows_per_beat : highlight > 0 ? highlight : 4;
    r->level_from = e.rows_per_beat > 0 ? "manifest" : highlight > 0 ? "highlight" : "default";
    tools::OggWriter writer;
    bool ok = writer.open(out_dir + "/" + name + ".ogg", fmt.rate, fmt.channels, kQuality, name, e.package, error);
    ok = ok && render(mod, fmt, r->rows_per_beat, writer, r);
    ok = writer.finish(error) && ok;
    openmpt_module_destroy(mod);
    if (!ok) return false;
    std::FILE* f = std::fopen((out_dir + "/" + name + ".beats.txt").c_str(), "w");
    if (!f) {
        *error = "cannot write " + out_dir + "/" + name + ".beats.txt";
        return false;
    }
    for (double t : r->beats) std::fprintf(f, "%.5f\n", t);
    return std::fclose(f) == 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s MANIFEST OUT_DIR\n", argv[0]);
        return 2;
    }
    const std::string out_dir = argv[2];
    std::string error;
    const std::vector<Entry> entries = read_manifest(argv[1], &error);
    if (entries.empty()) {
        std::fprintf(stderr, "tribbles-music-corpus: %s\n", error.empty() ? "no tracks in the manifest" : error.c_str());
        return 1;
    }
    ::mkdir(out_dir.c_str(), 0755);
    std::ostringstream table;
    table << "# name\tfile\tpackage\tmodule\tformat\trows_per_beat\tbpm\tseconds\ttempo_changes\tlevel_from\tsilent_beats\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        const Format& fmt = kFormats[i % 3];
        const std::string name = name_of(e);
        Rendered r;
        if (!make_track(e, fmt, out_dir, name, &r, &error)) {
            std::fprintf(stderr, "tribbles-music-corpus: %s\n", error.c_str());
            return 1;
        }
        char line[512];
        std::snprintf(line, sizeof line, "%s\t%s.ogg\t%s\t%s\t%s\t%d\t%.2f\t%.1f\t%d\t%s\t%d\n", name.c_str(), name.c_str(),
                      e.package.c_str(), e.module.c_str(), fmt.name, r.rows_per_beat, r.bpm, r.seconds, r.tempo_changes,
                      r.level_from.c_str(), r.silent_beats);
        table << line;
        std::fprintf(stderr, "%s", line);
    }
    std::FILE* f = std::fopen((out_dir + "/corpus.tsv").c_str(), "w");
    if (!f || std::fputs(table.str().c_str(), f) < 0 || std::fclose(f) != 0) {
        std::fprintf(stderr, "tribbles-music-corpus: cannot write %s/corpus.tsv\n", out_dir.c_str());
        return 1;
    }
    return 0;
}
