// tribbles: parses the command line, checks what can be checked before any
// window opens (outputs writable, data found), then hands over to the demo.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>

#include "app/app.h"
#include "demo/options.h"
#include "demo/tunables.h"
#include "audio/beat_cache.h"
#include "audio/track_analysis.h"
#include "bench/bench_command.h"
#include "core/data_paths.h"
#include "record/record_target.h"

using namespace tribbles;

namespace {

int bad_usage(const std::string& message) {
    std::fprintf(stderr, "tribbles: %s\n", message.c_str());
    return 2;
}

// Fails early (before an hour of rendering) when an output cannot be written.
// *created_dir: the --record folder it made (removed again if the run fails
// before writing into it).
bool check_outputs(const Options& o, std::string* created_dir, std::string* error) {
    if (!o.screenshot.empty() && !can_create_file(o.screenshot, error)) return false;
    if (!o.stats_path.empty() && !can_create_file(o.stats_path, error)) return false;
    const record::RecordTarget target = record::classify_record_target(o.record_path, is_directory(o.record_path));
    if (target.kind == record::RecordTarget::Kind::Video) return can_create_file(o.record_path, error);
    if (!o.record_path.empty()) {
        if (!is_directory(o.record_path)) {
            if (::mkdir(o.record_path.c_str(), 0777) != 0) {
                *error = "cannot create the --record directory " + o.record_path;
                return false;
            }
            *created_dir = o.record_path;
        }
        if (!can_create_file(o.record_path + "/frame_000000.png", error)) return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    std::string error;
    if (!parse_options(argc, argv, &options, &error)) return bad_usage(error);
    if (options.help) {
        std::fputs(usage_text().c_str(), stdout);
        return 0;
    }
    if (options.version) {
        std::printf("tribbles %s\n", TRIBBLES_VERSION);
        return 0;
    }
    Settings settings;
    for (const std::string& assignment : options.assignments)
        if (!settings.set_assignment(assignment, &error)) return bad_usage(error);
    settings.apply_quality(options.quality);
    if (options.list_settings) {
        std::fputs(settings.describe().c_str(), stdout);
        return 0;
    }
    if (!options.beats_path.empty()) {
        const std::string cache = settings.values().music.cache ? audio::beat_cache_dir() : std::string();
        return audio::print_beat_times(options.beats_path, cache, stdout);
    }
    const record::RecordTarget target = record::classify_record_target(options.record_path, is_directory(options.record_path));
    if (target.kind == record::RecordTarget::Kind::Unknown) return bad_usage(record::unknown_container_message(target));
    DataPaths paths;
    std::string created_dir;
    if (!find_data_paths(argv[0], &paths, &error) || !check_outputs(options, &created_dir, &error)) {
        std::fprintf(stderr, "tribbles: %s\n", error.c_str());
        return 1;
    }
    if (options.bench) return run_bench_command(options, settings, paths);
    const int status = run_demo(options, settings, paths);
    if (status != 0 && !created_dir.empty()) ::rmdir(created_dir.c_str()); // only if still empty
    return status;
}
