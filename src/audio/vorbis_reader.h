// Streaming Ogg Vorbis decoding with stb_vorbis, behind the guard
// (ogg/ogg_guard.h): only files whose pages and headers passed it are handed
// to the decoder, mapped into memory. Memory is the decoder's state (a few
// hundred KiB), one decoded block and about 1 MiB of the file's pages
// (page cache, not heap), whatever the track's length: nothing is decoded
// whole.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "audio/ogg/ogg_guard.h"

struct stb_vorbis;

namespace tribbles::audio {

class VorbisReader {
public:
    VorbisReader() = default;
    ~VorbisReader();
    VorbisReader(const VorbisReader&) = delete;
    VorbisReader& operator=(const VorbisReader&) = delete;

    // Checks and opens the file; false with one line in *error.
    bool open(const std::string& path, std::string* error);
    void close();
    bool is_open() const { return decoder_ != nullptr; }

    int channels() const { return info_.stream.channels; }
    int sample_rate() const { return info_.stream.sample_rate; }
    const OggFileInfo& info() const { return info_; }
    const std::string& path() const { return path_; }

    // The next decoded block, planar: *channels[c][i] for i < the returned
    // frame count, valid until the next call. 0 at the end of the track or
    // on a decoding error (error() then says which).
    int read_planar(float*** channels);
    // Interleaved 16-bit frames for `out_channels` (1 or 2: stb_vorbis
    // mixes the file's channels down or up). Returns frames written.
    int read_s16(std::int16_t* out, int out_channels, int max_frames);
    // Back to the first sample (for looping).
    bool rewind();

    // Non-empty after the decoder reported damage (not at a clean end).
    const std::string& error() const { return error_; }

private:
    void note_error();
    void* map_file(std::FILE* file);
    void release_read_pages();

    stb_vorbis* decoder_ = nullptr;
    void* mapped_ = nullptr; // the file, mapped read-only (null: decoded through a FILE)
    std::size_t mapped_size_ = 0;
    std::size_t released_ = 0; // the mapping's pages before this offset were given back
    OggFileInfo info_;
    std::string path_, error_;
};

} // namespace tribbles::audio
