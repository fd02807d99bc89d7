#include "audio/music.h"

#include <cmath>
#include <cstdio>

#include "audio/beat_cache.h"
#include "audio/track_analysis.h"

namespace tribbles::audio {

void Music::init(const MusicDesc& desc) {
    desc_ = desc;
    if (desc.path.empty()) return;
    std::string error;
    reader_ = std::make_unique<VorbisReader>();
    AnalysisReport report;
    if (!reader_->open(desc.path, &error) ||
        !analyze_reader(*reader_, desc.use_cache ? beat_cache_dir() : std::string(), &track_, &report, &error)) {
        std::fprintf(stderr, "tribbles: music: %s; the demo goes on without music\n", error.c_str());
        reader_.reset();
        return;
    }
    loaded_ = true;
    analysis_ms_ = report.seconds * 1000.0;
    from_cache_ = report.from_cache;
    if (!desc.open_device) return;
    if (!device_.open(&error) || !player_.start(reader_.get(), &device_, desc.player, &error)) {
        std::fprintf(stderr, "tribbles: %s: the music is silent, its beat follows the demo clock\n", error.c_str());
        player_.stop();
        device_.close();
    }
}

void Music::update(double dt) {
    if (!loaded_) return;
    demo_time_ += dt;
    if (player_.playing()) {
        player_.update();
        track_time_ = player_.heard_seconds();
        finished_ = player_.finished();
    } else {
        const double d = track_.duration_s;
        track_time_ = desc_.loop && d > 0 ? std::fmod(demo_time_, d) : std::min(demo_time_, d);
        finished_ = !desc_.loop && demo_time_ >= d;
    }
    beat_ = track_.energy(track_time_);
    ++frames_;
    beat_sum_ += beat_;
    beat_max_ = std::max(beat_max_, beat_);
    if (beat_ > 0.5f) ++beat_frames_;
}

void Music::write_stats(JsonWriter& j) const {
    if (loaded_) j.value("track", desc_.path);
    else j.null("track");
    if (player_.playing() || device_.is_open()) j.value("device", device_.name);
    else j.null("device");
    j.value("duration_s", loaded_ ? track_.duration_s : 0.0);
    j.value("analysis_ms", analysis_ms_);
    j.value("beats", (long long)track_.beats.size());
    j.value("bpm", track_.bpm);
    j.value("backbeat", track_.backbeat);
    j.value("cached", from_cache_);
    j.value("clock", player_.playing() ? "device" : "demo");
    j.value("latency_ms", player_.latency_seconds() * 1000.0);
    j.value("underruns", player_.underruns());
    j.value("beat_mean", frames_ ? beat_sum_ / double(frames_) : 0.0);
    j.value("beat_max", double(beat_max_));
    j.value("beat_frames", (long long)beat_frames_); // frames with energy above 0.5
    j.value("beat_last", double(beat_));
}


MusicDesc music_desc_from(const MusicTunables& t, const std::string& path, bool open_device) {
    MusicDesc d;
    d.path = path;
    d.open_device = open_device;
    d.loop = t.loop;
    d.use_cache = t.cache;
    d.player.buffers = t.buffers;
    d.player.buffer_ms = t.buffer_ms;
    return d;
}

TunableTable<MusicTunables> music_tunable_table() {
    using T = MusicTunables;
    return {
        {&T::loop,      "music.loop",      0,  1,   {1,  1,  1},
         "loop the track (0: the demo ends when the track does)"},
        {&T::buffers,   "music.buffers",   2,  16,  {4,  4,  4},
         "OpenAL streaming buffers queued: more rides out longer frame stalls, more memory"},
        {&T::buffer_ms, "music.buffer_ms", 10, 500, {60, 60, 60},
         "length of each streaming buffer: longer rides out stalls, decodes in bigger bursts"},
        {&T::cache,     "music.cache",     0,  1,   {1,  1,  1},
         "keep each track's beat analysis on disk and reuse it (0: analyse every start)"},
    };
}

} // namespace tribbles::audio
