#include "audio/bench/music_bench.h"

#include <sys/wait.h>
#include <unistd.h>

#include <ctime>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "audio/analysis/beat_analyzer.h"
#include "audio/analysis/beat_eval.h"
#include "audio/bench/aubio_peer.h"
#include "audio/synth/test_tracks.h"
#include "audio/track_analysis.h"
#include "audio/vorbis_reader.h"

namespace tribbles::audio {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double process_cpu_seconds() {
    timespec t{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Renders a track into memory (the synthesis is not what is timed).
std::vector<float> render(synth::TrackSynth& s) {
    std::vector<float> pcm, block(std::size_t(4096 * s.channels()));
    pcm.reserve(std::size_t(s.total_frames() * s.channels()));
    while (const int n = s.render(block.data(), 4096))
        pcm.insert(pcm.end(), block.begin(), block.begin() + std::ptrdiff_t(n * s.channels()));
    return pcm;
}

bool write_wav16(const std::string& path, const std::vector<float>& pcm, int rate, int channels) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    auto u32 = [&](std::uint32_t v) { std::fwrite(&v, 4, 1, f); };
    auto u16 = [&](std::uint16_t v) { std::fwrite(&v, 2, 1, f); };
    const std::uint32_t bytes = std::uint32_t(pcm.size() * 2);
    std::fwrite("RIFF", 1, 4, f);
    u32(36 + bytes);
    std::fwrite("WAVEfmt ", 1, 8, f);
    u32(16);
    u16(1);
    u16(std::uint16_t(channels));
    u32(std::uint32_t(rate));
    u32(std::uint32_t(rate * channels * 2));
    u16(std::uint16_t(channels * 2));
    u16(16);
    std::fwrite("data", 1, 4, f);
    u32(bytes);
    for (float v : pcm) {
        const std::int16_t s = std::int16_t(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f));
        std::fwrite(&s, 2, 1, f);
    }
    return std::fclose(f) == 0;
}

long status_kib(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
    return -1;
}

// Analyses `path` in a forked child and returns its high-water RSS above
// the RSS it started with, in MiB (-1 if it could not be measured).
double peak_analysis_mib(const std::string& path) {
    int fd[2];
    if (::pipe(fd) != 0) return -1;
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fd[0]);
        const long start = status_kib("VmRSS:");
        BeatTrack t;
        AnalysisReport r;
        std::string e;
        long peak = -1;
        if (analyze_file(path, &t, &r, &e)) peak = status_kib("VmHWM:") - start;
        if (::write(fd[1], &peak, sizeof peak) != sizeof peak) _exit(1);
        _exit(0);
    }
    ::close(fd[1]);
    long peak = -1;
    if (pid < 0 || ::read(fd[0], &peak, sizeof peak) != sizeof peak) peak = -1;
    ::close(fd[0]);
    if (pid > 0) ::waitpid(pid, nullptr, 0);
    return peak < 0 ? -1 : double(peak) / 1024.0;
}

BenchTrack run_track(const synth::TestTrack& tt, bool aubio, const std::string& work_dir) {
    synth::TrackSynth s(tt.spec);
    const std::vector<float> pcm = render(s);
    BenchTrack b;
    b.name = tt.spec.name;
    b.trap = tt.trap;
    b.true_bpm = tt.spec.bpm;
    b.audio_s = s.duration_s();
    const auto start = Clock::now();
    BeatAnalyzer analyzer(s.sample_rate(), s.channels());
    const int frames = int(pcm.size()) / s.channels();
    for (int at = 0; at < frames; at += 4096)
        analyzer.push_interleaved(pcm.data() + std::size_t(at * s.channels()), std::min(4096, frames - at));
    const BeatTrack track = analyzer.finish();
    b.analysis_s = seconds_since(start);
    b.found_bpm = track.bpm;
    const BeatScore sc = score_beats(track.beats, s.beats());
    b.f = sc.f;
    b.precision = sc.precision;
    b.recall = sc.recall;
    if (aubio) {
        const std::string wav = work_dir + "/" + b.name + ".wav";
        if (write_wav16(wav, pcm, s.sample_rate(), s.channels())) {
            b.aubio_f = score_beats(aubio_beats(wav), s.beats()).f;
            std::remove(wav.c_str());
        }
    }
    return b;
}

} // namespace

MusicBenchResult run_music_bench(const MusicBenchDesc& desc) {
    MusicBenchResult r;
    const bool aubio = desc.compare_aubio && have_aubio();
    double audio = 0, analysis = 0;
    for (const synth::TestTrack& tt : synth::beat_test_tracks(desc.track_seconds)) {
        r.tracks.push_back(run_track(tt, aubio, desc.work_dir));
        audio += r.tracks.back().audio_s;
        analysis += r.tracks.back().analysis_s;
    }
    r.min_f = 1;
    double aubio_sum = 0;
    for (const BenchTrack& t : r.tracks) {
        r.mean_f += t.f / double(r.tracks.size());
        r.min_f = std::min(r.min_f, t.f);
        if (t.aubio_f >= 0) {
            aubio_sum += t.aubio_f;
            r.aubio_min_f = r.aubio_min_f < 0 ? t.aubio_f : std::min(r.aubio_min_f, t.aubio_f);
            r.aubio_max_f = std::max(r.aubio_max_f, t.aubio_f);
        }
    }
    if (aubio && !r.tracks.empty()) r.aubio_mean_f = aubio_sum / double(r.tracks.size());
    r.analysis_ms_per_minute = audio > 0 ? 1000.0 * analysis / (audio / 60.0) : 0;

    r.random_min_f = 1;
    for (const synth::TestTrack& tt : synth::random_test_tracks(desc.random_tracks, 7, desc.track_seconds)) {
        const BenchTrack b = run_track(tt, false, desc.work_dir);
        ++r.random_count;
        r.random_mean_f += b.f;
        r.random_min_f = std::min(r.random_min_f, b.f);
        if (b.f < 0.9) ++r.random_below;
    }
    if (r.random_count) r.random_mean_f /= r.random_count;
    else r.random_min_f = 0;

    for (const std::string& path : desc.ogg_files) {
        BenchFile f;
        f.path = path;
        VorbisReader reader;
        std::string error;
        if (!reader.open(path, &error)) {
            std::fprintf(stderr, "music bench: %s\n", error.c_str());
            continue;
        }
        auto start = Clock::now();
        float** block = nullptr;
        std::int64_t frames = 0;
        while (const int n = reader.read_planar(&block)) frames += n;
        f.decode_s = seconds_since(start);
        f.decoder = reader.decoder_name();
        f.audio_s = double(frames) / reader.sample_rate();
        f.whole_mib = double(frames) * reader.channels() * sizeof(float) / (1024.0 * 1024.0);
        BeatTrack track;
        AnalysisReport report;
        start = Clock::now();
        const double cpu_start = process_cpu_seconds();
        if (analyze_file(path, &track, &report, &error)) {
            f.total_s = seconds_since(start);
            f.total_cpu_s = process_cpu_seconds() - cpu_start;
            f.beats = int(track.beats.size());
            f.bpm = track.bpm;
        }
        f.peak_mib = peak_analysis_mib(path);
        r.files.push_back(f);
    }
    return r;
}

void write_music_bench_json(JsonWriter& j, const MusicBenchResult& r) {
    j.value("mean_f", r.mean_f).value("min_f", r.min_f).value("tolerance_ms", 70);
    j.value("analysis_ms_per_minute_pcm", r.analysis_ms_per_minute);
    if (r.aubio_mean_f >= 0) j.value("aubio_mean_f", r.aubio_mean_f).value("aubio_min_f", r.aubio_min_f).value("aubio_max_f", r.aubio_max_f);
    j.begin_array("tracks");
    for (const BenchTrack& t : r.tracks) {
        j.begin_object();
        j.value("name", t.name).value("trap", t.trap).value("true_bpm", t.true_bpm).value("found_bpm", t.found_bpm);
        j.value("f", t.f).value("precision", t.precision).value("recall", t.recall);
        j.value("audio_s", t.audio_s).value("analysis_ms", 1000.0 * t.analysis_s);
        if (t.aubio_f >= 0) j.value("aubio_f", t.aubio_f);
        j.end_object();
    }
    j.end_array();
    j.begin_object("random_grooves").value("count", r.random_count).value("mean_f", r.random_mean_f);
    j.value("min_f", r.random_min_f).value("below_0_9", r.random_below).end_object();
    j.begin_array("files");
    for (const BenchFile& f : r.files) {
        j.begin_object();
        j.value("path", f.path).value("audio_s", f.audio_s).value("beats", f.beats).value("bpm", f.bpm);
        j.value("decode_ms_per_minute", 1000.0 * f.decode_s / (f.audio_s / 60.0));
        j.value("total_ms_per_minute", 1000.0 * f.total_s / (f.audio_s / 60.0));
        j.value("times_real_time", f.total_s > 0 ? f.audio_s / f.total_s : 0.0);
        j.value("decoder", f.decoder).value("total_cpu_ms_per_minute", 1000.0 * f.total_cpu_s / (f.audio_s / 60.0));
        j.value("times_real_time_cpu", f.total_cpu_s > 0 ? f.audio_s / f.total_cpu_s : 0.0);
        j.value("peak_analysis_mib", f.peak_mib).value("decoded_whole_mib", f.whole_mib);
        j.end_object();
    }
    j.end_array();
}

std::string music_bench_table(const MusicBenchResult& r) {
    std::ostringstream o;
    char line[512];
    std::snprintf(line, sizeof line, "%-20s %8s %8s %6s %6s %6s %9s%s\n", "track", "true BPM", "found", "F", "P", "R",
                  "ms/min", r.aubio_mean_f >= 0 ? "  aubio F" : "");
    o << line;
    for (const BenchTrack& t : r.tracks) {
        std::snprintf(line, sizeof line, "%-20s %8.1f %8.1f %6.3f %6.2f %6.2f %9.1f", t.name.c_str(), t.true_bpm, t.found_bpm,
                      t.f, t.precision, t.recall, 1000.0 * t.analysis_s / (t.audio_s / 60.0));
        o << line;
        if (t.aubio_f >= 0) {
            std::snprintf(line, sizeof line, "  %7.3f", t.aubio_f);
            o << line;
        }
        o << "\n";
    }
    std::snprintf(line, sizeof line, "mean F %.3f (min %.3f); analysis %.1f ms per minute of PCM (%.0fx real time)\n", r.mean_f,
                  r.min_f, r.analysis_ms_per_minute, r.analysis_ms_per_minute > 0 ? 60000.0 / r.analysis_ms_per_minute : 0.0);
    o << line;
    if (r.aubio_mean_f >= 0) {
        std::snprintf(line, sizeof line, "aubio beat on the same tracks: mean F %.3f (%.3f .. %.3f)\n", r.aubio_mean_f,
                      r.aubio_min_f, r.aubio_max_f);
        o << line;
    }
    if (r.random_count) {
        std::snprintf(line, sizeof line, "%d random grooves: mean F %.3f, min %.3f, %d below 0.9\n", r.random_count,
                      r.random_mean_f, r.random_min_f, r.random_below);
        o << line;
    }
    for (const BenchFile& f : r.files) {
        std::snprintf(line, sizeof line,
                      "%s: %.0f s, %d beats at %.1f BPM; decode (%s) %.0f ms/min, decode+analysis %.0f ms/min (%.0fx real "
                      "time; CPU %.0f ms/min, %.0fx); peak memory of analysis %.1f MiB (decoded whole: %.0f MiB)\n",
                      f.path.c_str(), f.audio_s, f.beats, f.bpm, f.decoder.c_str(), 1000.0 * f.decode_s / (f.audio_s / 60.0),
                      1000.0 * f.total_s / (f.audio_s / 60.0), f.total_s > 0 ? f.audio_s / f.total_s : 0.0,
                      1000.0 * f.total_cpu_s / (f.audio_s / 60.0), f.total_cpu_s > 0 ? f.audio_s / f.total_cpu_s : 0.0,
                      f.peak_mib, f.whole_mib);
        o << line;
    }
    return o.str();
}

} // namespace tribbles::audio
