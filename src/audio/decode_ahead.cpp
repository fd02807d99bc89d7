#include "audio/decode_ahead.h"

#include <algorithm>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "audio/vorbis_reader.h"

namespace tribbles::audio {
namespace {

constexpr int kChunks = 8;
constexpr int kChunkFrames = 8192;
// The analysis, faster than a decoder, wakes when this many chunks are
// ready (or a segment's last) and takes all there are: each wake costs a
// context switch.
constexpr int kBatch = kChunks / 2;

struct Chunk {
    std::vector<float> samples; // planar: channel c at c * kChunkFrames
    int frames = 0;
    bool ends_segment = false;
};

// One decoding thread's chunks: it fills them in turn, the analysis empties
// them in the same turn.
class ChunkRing {
public:
    explicit ChunkRing(int channels) {
        for (auto& c : chunks_) c.samples.resize(std::size_t(channels) * kChunkFrames);
    }

    // The decoder's side: the chunk to fill next (null once the analysis
    // gave up), handed over by publish(); finish() after the last.
    Chunk* wait_empty() {
        std::unique_lock<std::mutex> lock(mutex_);
        space_.wait(lock, [&] { return full_ < kChunks || abandoned_; });
        return abandoned_ ? nullptr : &chunks_[std::size_t(write_ % kChunks)];
    }
    void publish(bool ends_segment) {
        std::lock_guard<std::mutex> lock(mutex_);
        chunks_[std::size_t(write_++ % kChunks)].ends_segment = ends_segment;
        ends_ += ends_segment;
        if (++full_ >= kBatch || ends_segment) ready_.notify_one();
    }
    void finish() {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
        ready_.notify_one();
    }

    // The analysis' side: the next chunk, null once the decoder finished
    // and every chunk was taken; release() when drained.
    Chunk* next() {
        std::unique_lock<std::mutex> lock(mutex_);
        if (full_ == 0) ready_.wait(lock, [&] { return full_ >= kBatch || ends_ > 0 || done_; });
        return full_ == 0 ? nullptr : &chunks_[std::size_t(read_ % kChunks)];
    }
    void release() {
        std::lock_guard<std::mutex> lock(mutex_);
        Chunk& c = chunks_[std::size_t(read_++ % kChunks)];
        ends_ -= c.ends_segment;
        c.frames = 0;
        c.ends_segment = false;
        --full_;
        space_.notify_one();
    }
    void abandon() {
        std::lock_guard<std::mutex> lock(mutex_);
        abandoned_ = true;
        space_.notify_one();
    }

private:
    Chunk chunks_[kChunks];
    std::mutex mutex_;
    std::condition_variable ready_, space_; // chunks to drain, room to fill
    long write_ = 0, read_ = 0;
    int full_ = 0, ends_ = 0; // chunks filled and not yet drained; of them, segments' last
    bool done_ = false, abandoned_ = false;
};

// A decoding thread: every block the reader gives into the ring, each chunk
// within one segment, the last chunk of each of its segments marked
// (`first` is its first segment, `step` the distance to its next).
void fill(VorbisReader& reader, ChunkRing& ring, int first, int step) {
    float** block = nullptr;
    Chunk* chunk = ring.wait_empty();
    for (int segment = first; chunk;) {
        const int n = reader.read_planar(&block);
        if (n == 0) break;
        for (; chunk && segment < reader.segment(); segment += step) { // its segments before this block are done
            ring.publish(true);
            chunk = ring.wait_empty();
        }
        for (int at = 0; chunk && at < n;) {
            const int take = std::min(n - at, kChunkFrames - chunk->frames);
            for (int c = 0; c < reader.channels(); ++c)
                std::copy(block[c] + at, block[c] + at + take,
                          chunk->samples.data() + std::size_t(c) * kChunkFrames + std::size_t(chunk->frames));
            chunk->frames += take;
            at += take;
            if (chunk->frames == kChunkFrames) {
                ring.publish(false);
                chunk = ring.wait_empty();
            }
        }
    }
    if (chunk) ring.publish(true);
    ring.finish();
}

// This thread: segment s from ring s % rings, in turn, cut at the end
// page's granule (segmented decoders do not cut the last block).
void drain(const std::vector<std::unique_ptr<ChunkRing>>& rings, int channels, std::int64_t last_frame,
           const PlanarSink& sink) {
    std::vector<const float*> planes(static_cast<std::size_t>(channels));
    std::int64_t given = 0;
    for (std::size_t s = 0;; ++s) {
        ChunkRing& ring = *rings[s % rings.size()];
        for (;;) {
            Chunk* chunk = ring.next();
            if (!chunk) return; // that decoder is done: the track ends before segment s
            std::int64_t n = chunk->frames;
            if (last_frame >= 0) n = std::min(n, last_frame - given);
            for (int c = 0; c < channels; ++c) planes[std::size_t(c)] = chunk->samples.data() + std::size_t(c) * kChunkFrames;
            if (n > 0) sink(planes.data(), int(n));
            given += std::max<std::int64_t>(n, 0);
            const bool ends = chunk->ends_segment;
            ring.release();
            if (ends) break;
        }
    }
}

bool first_error(const VorbisReader& a, const VorbisReader* b, std::string* error) {
    const std::string& e = !a.error().empty() || !b ? a.error() : b->error();
    if (e.empty()) return true;
    *error = e;
    return false;
}

} // namespace

bool decode_here(VorbisReader& reader, const PlanarSink& sink, std::string* error) {
    float** block = nullptr;
    while (const int n = reader.read_planar(&block)) sink(block, n);
    return first_error(reader, nullptr, error);
}

bool decode_ahead(VorbisReader& reader, const PlanarSink& sink, std::string* error, int threads, int segment_packets) {
    if (std::thread::hardware_concurrency() < 2) return decode_here(reader, sink, error);
    // A second reader of the same file where the decoder can share the work.
    std::unique_ptr<VorbisReader> second;
    if (threads >= 2 && reader.decode_segments(0, 2, segment_packets)) {
        second = std::make_unique<VorbisReader>();
        std::string why;
        if (!second->open(reader.path(), &why) || second->info().fingerprint != reader.info().fingerprint ||
            !second->decode_segments(1, 2, segment_packets)) {
            *error = why.empty() ? reader.path() + ": changed while being read" : why;
            return false;
        }
    }
    std::vector<VorbisReader*> readers{&reader};
    if (second) readers.push_back(second.get());
    std::vector<std::unique_ptr<ChunkRing>> rings;
    for (std::size_t i = 0; i < readers.size(); ++i) rings.push_back(std::make_unique<ChunkRing>(reader.channels()));
    std::vector<std::thread> decoders;
    try {
        for (std::size_t i = 0; i < readers.size(); ++i)
            decoders.emplace_back(fill, std::ref(*readers[i]), std::ref(*rings[i]), int(i), int(readers.size()));
    } catch (const std::system_error&) { // no thread: all here, from the start
        for (auto& r : rings) r->abandon();
        for (auto& d : decoders) d.join();
        return reader.rewind() && decode_here(reader, sink, error);
    }
    drain(rings, reader.channels(), reader.info().last_granule, sink);
    for (auto& r : rings) r->abandon(); // a decoder still filling stops
    for (auto& d : decoders) d.join();
    return first_error(reader, second.get(), error);
}

} // namespace tribbles::audio
