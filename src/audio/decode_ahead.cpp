#include "audio/decode_ahead.h"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "audio/vorbis_reader.h"

namespace tribbles::audio {
namespace {

constexpr int kChunks = 8;
constexpr int kChunkFrames = 8192;
// The analysis, faster than the decoder, wakes when this many chunks are
// ready and takes all there are: each wake costs a context switch.
constexpr int kBatch = kChunks / 2;

// A ring of chunks: the decoder fills them in turn, the analysis empties
// them in the same turn.
class ChunkRing {
public:
    explicit ChunkRing(int channels) : channels_(channels) {
        for (auto& c : chunks_) c.samples.resize(std::size_t(channels) * kChunkFrames);
    }

    // The decoding thread: the whole track, chunk by chunk.
    void fill_from(VorbisReader& reader) {
        float** block = nullptr;
        Chunk* chunk = wait_empty();
        while (const int n = reader.read_planar(&block)) {
            for (int at = 0; at < n;) {
                const int take = std::min(n - at, kChunkFrames - chunk->frames);
                for (int c = 0; c < channels_; ++c)
                    std::copy(block[c] + at, block[c] + at + take,
                              chunk->samples.data() + std::size_t(c) * kChunkFrames + std::size_t(chunk->frames));
                chunk->frames += take;
                at += take;
                if (chunk->frames == kChunkFrames) {
                    publish();
                    chunk = wait_empty();
                }
            }
        }
        std::lock_guard<std::mutex> lock(mutex_);
        full_ += chunk->frames > 0; // the last, partial chunk
        done_ = true;
        ready_.notify_one();
    }

    // This thread: every chunk to the sink.
    void drain_to(const PlanarSink& sink) {
        std::vector<const float*> planes(static_cast<std::size_t>(channels_));
        for (;;) {
            std::unique_lock<std::mutex> lock(mutex_);
            if (full_ == 0) ready_.wait(lock, [&] { return full_ >= kBatch || done_; });
            if (full_ == 0) return;
            Chunk& chunk = chunks_[std::size_t(read_ % kChunks)];
            lock.unlock();
            for (int c = 0; c < channels_; ++c) planes[std::size_t(c)] = chunk.samples.data() + std::size_t(c) * kChunkFrames;
            sink(planes.data(), chunk.frames);
            chunk.frames = 0;
            lock.lock();
            ++read_;
            --full_;
            space_.notify_one();
        }
    }

private:
    struct Chunk {
        std::vector<float> samples; // planar: channel c at c * kChunkFrames
        int frames = 0;
    };

    Chunk* wait_empty() {
        std::unique_lock<std::mutex> lock(mutex_);
        space_.wait(lock, [&] { return full_ < kChunks; });
        return &chunks_[std::size_t(write_ % kChunks)];
    }
    void publish() {
        std::lock_guard<std::mutex> lock(mutex_);
        ++write_;
        if (++full_ >= kBatch) ready_.notify_one();
    }

    int channels_;
    Chunk chunks_[kChunks];
    std::mutex mutex_;
    std::condition_variable ready_, space_; // chunks to drain, room to fill
    long write_ = 0, read_ = 0;
    int full_ = 0; // chunks filled and not yet drained
    bool done_ = false;
};

} // namespace

void decode_here(VorbisReader& reader, const PlanarSink& sink) {
    float** block = nullptr;
    while (const int n = reader.read_planar(&block)) sink(block, n);
}

void decode_ahead(VorbisReader& reader, const PlanarSink& sink) {
    if (std::thread::hardware_concurrency() < 2) return decode_here(reader, sink);
    ChunkRing ring(reader.channels());
    std::thread decoder;
    try {
        decoder = std::thread([&] { ring.fill_from(reader); });
    } catch (const std::system_error&) {
        return decode_here(reader, sink);
    }
    ring.drain_to(sink);
    decoder.join();
}

} // namespace tribbles::audio
