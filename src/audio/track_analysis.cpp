#include "audio/track_analysis.h"

#include <chrono>

#include "audio/analysis/beat_analyzer.h"
#include "audio/beat_cache.h"
#include "audio/decode_ahead.h"
#include "audio/vorbis_reader.h"

namespace tribbles::audio {

bool analyze_file(const std::string& path, BeatTrack* track, AnalysisReport* report, std::string* error) {
    const auto start = std::chrono::steady_clock::now();
    VorbisReader reader;
    if (!reader.open(path, error) || !analyze_reader(reader, {}, track, report, error)) return false;
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return true;
}

bool analyze_reader(VorbisReader& reader, const std::string& cache_dir, BeatTrack* track, AnalysisReport* report,
                    std::string* error) {
    const auto start = std::chrono::steady_clock::now();
    report->sample_rate = reader.sample_rate();
    report->channels = reader.channels();
    const std::uint64_t key = reader.info().fingerprint;
    if (load_cached_beats(cache_dir, key, track)) {
        report->from_cache = true;
        report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return true;
    }
    const std::string& path = reader.path();
    BeatAnalyzer analyzer(reader.sample_rate(), reader.channels());
    if (!decode_ahead(reader, [&](const float* const* block, int n) { analyzer.push_planar(block, n); }, error))
        return false;
    if (analyzer.frames() == 0) {
        *error = path + ": holds no audio";
        return false;
    }
    *track = analyzer.finish();
    report->from_cache = false;
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    store_cached_beats(cache_dir, key, *track);
    return true;
}

int print_beat_times(const std::string& path, const std::string& cache_dir, std::FILE* out) {
    VorbisReader reader;
    BeatTrack track;
    AnalysisReport report;
    std::string error;
    if (!reader.open(path, &error) || !analyze_reader(reader, cache_dir, &track, &report, &error)) {
        std::fprintf(stderr, "tribbles: %s\n", error.c_str());
        return 1;
    }
    for (double t : track.beats) std::fprintf(out, "%.3f\n", t);
    return std::fflush(out) == 0 ? 0 : 1;
}

} // namespace tribbles::audio
