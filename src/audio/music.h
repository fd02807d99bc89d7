// The demo's music: load and check the track, analyse its beats once (or
// take them from the cache), play it on the audio device, and each frame
// sample the beat energy at the position the listener hears.
//
// Clocks: with a device the position is the device's (offset minus
// latency, music_player.h), so what is seen matches what is heard. Headless
// runs never open a device: their beat follows the virtual demo clock, so
// runs with music stay reproducible to the pixel (a device's clock would
// not be). Without a device, in a window, the demo clock stands in too.
//
// Nothing here is fatal: a missing or damaged track, or no device, is one
// line on stderr and the demo goes on (silent, on its clock).
#pragma once
#include <memory>
#include <string>

#include "audio/analysis/beat_track.h"
#include "audio/audio_device.h"
#include "audio/music_player.h"
#include "audio/vorbis_reader.h"
#include "core/json_writer.h"
#include "core/tunable.h"

namespace tribbles::audio {

// The music knobs (music.*); defaults are every preset's. The streaming
// ring's come from the player's own desc.
struct MusicTunables {
    bool loop = true;                           // music.loop: false: finished() at the track's end
    int buffers = MusicPlayerDesc{}.buffers;    // music.buffers
    int buffer_ms = MusicPlayerDesc{}.buffer_ms; // music.buffer_ms
    bool cache = true;                          // music.cache: keep beat analyses on disk
};

struct MusicDesc {
    std::string path;        // empty: no music
    bool open_device = true; // false: silent, on the demo clock (headless)
    bool loop = MusicTunables{}.loop;
    bool use_cache = MusicTunables{}.cache;
    MusicPlayerDesc player;
};
MusicDesc music_desc_from(const MusicTunables& tunables, const std::string& path, bool open_device);
TunableTable<MusicTunables> music_tunable_table();

class Music {
public:
    void init(const MusicDesc& desc);
    // Advances the demo clock by dt, keeps the device fed, samples the beat.
    void update(double dt);

    float beat() const { return beat_; }          // beat energy now, 0..1 (view.beat)
    double track_seconds() const { return track_time_; }
    bool has_track() const { return loaded_; }
    bool finished() const { return finished_; }   // only when not looping
    const BeatTrack& track() const { return track_; }

    // The --stats "audio" section.
    void write_stats(JsonWriter& j) const;

private:
    MusicDesc desc_;
    bool loaded_ = false, finished_ = false;
    BeatTrack track_;
    double analysis_ms_ = 0;
    bool from_cache_ = false;
    std::unique_ptr<VorbisReader> reader_;
    AudioDevice device_;
    MusicPlayer player_;
    double demo_time_ = 0, track_time_ = 0;
    float beat_ = 0;
    // Over the run, for --stats.
    std::uint64_t frames_ = 0, beat_frames_ = 0;
    double beat_sum_ = 0;
    float beat_max_ = 0;
};

} // namespace tribbles::audio
