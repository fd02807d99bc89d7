// Streams a decoded track to OpenAL through a small ring of buffers: each
// update refills the buffers the device has played, so memory is
// buffers x buffer length (~60 KiB), never the track. Loops seamlessly or
// stops at the end. The playback position is what the listener hears now:
// the source's offset minus the device's latency (AL_SOFT_source_latency),
// counted from the start of the track.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "audio/audio_device.h"
#include "audio/vorbis_reader.h"

namespace tribbles::audio {

struct MusicPlayerDesc {
    int buffers = 4;        // in the queue (2..16)
    int buffer_ms = 60;     // each
    bool loop = true;
};

class MusicPlayer {
public:
    MusicPlayer() = default;
    ~MusicPlayer() { stop(); }
    MusicPlayer(const MusicPlayer&) = delete;
    MusicPlayer& operator=(const MusicPlayer&) = delete;

    // Starts playing `reader` (rewound) on `device`; false with one line.
    bool start(VorbisReader* reader, const AudioDevice* device, const MusicPlayerDesc& desc, std::string* error);
    // Refills played buffers, restarts after an underrun. Call every frame.
    void update();
    void stop();

    bool playing() const { return source_ != 0; }
    bool finished() const { return finished_; }
    // Seconds into the track the listener hears now (wraps when looping).
    double heard_seconds() const;
    double latency_seconds() const { return latency_; }
    int underruns() const { return underruns_; }

private:
    int fill(unsigned buffer);   // decodes into one buffer; frames written
    bool refill(unsigned buffer); // fills and queues it; false at the end of the track

    VorbisReader* reader_ = nullptr;
    const AudioDevice* device_ = nullptr;
    MusicPlayerDesc desc_;
    unsigned source_ = 0;
    std::vector<unsigned> buffers_;
    std::vector<std::int16_t> pcm_;
    // Where in the (looped) track each queued buffer starts, oldest first: a ring.
    static constexpr int kMaxBuffers = 16;
    std::array<std::int64_t, kMaxBuffers> queued_start_{};
    int queue_head_ = 0, queue_count_ = 0;
    std::int64_t decoded_ = 0;       // track frames decoded into buffers so far, this loop
    std::int64_t track_frames_ = -1; // known after the first loop
    int out_channels_ = 2, format_ = 0;
    bool end_of_track_ = false, finished_ = false;
    mutable double latency_ = 0;
    int underruns_ = 0;
};

} // namespace tribbles::audio
