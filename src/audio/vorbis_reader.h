// Streaming Ogg Vorbis decoding behind the guard (ogg/ogg_guard.h): only
// files whose pages and headers passed it are handed to a decoder
// (decode/vorbis_decoder.h: libavcodec where the build has FFmpeg, else
// stb_vorbis), which reads the same open file through stdio. Memory is the
// decoder's state (a few hundred KiB), one decoded block and one Ogg page,
// whatever the track's length: nothing is decoded whole.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "audio/decode/vorbis_decoder.h"
#include "audio/ogg/ogg_guard.h"

namespace tribbles::audio {

class VorbisReader {
public:
    VorbisReader();
    ~VorbisReader();
    VorbisReader(const VorbisReader&) = delete;
    VorbisReader& operator=(const VorbisReader&) = delete;

    // Checks and opens the file; false with one line in *error.
    bool open(const std::string& path, std::string* error, VorbisDecoderKind kind = VorbisDecoderKind::fastest);
    void close();
    bool is_open() const { return decoder_ != nullptr; }

    int channels() const { return info_.stream.channels; }
    int sample_rate() const { return info_.stream.sample_rate; }
    const OggFileInfo& info() const { return info_; }
    const std::string& path() const { return path_; }
    const char* decoder_name() const { return decoder_ ? decoder_->name() : ""; }

    // The next decoded block, planar: *channels[c][i] for i < the returned
    // frame count, valid until the next call. 0 at the end of the track or
    // on a decoding error (error() then says which).
    int read_planar(float*** channels);
    // Interleaved 16-bit frames for `out_channels` (1 or 2: the file's
    // channels are mixed down or up, decode/pcm_s16.h). Returns frames
    // written. Not to be mixed with read_planar between rewinds.
    int read_s16(std::int16_t* out, int out_channels, int max_frames);
    // Back to the first sample (for looping), and no longer by segments.
    bool rewind();
    // Decoding by segments (decode/vorbis_decoder.h): false where the
    // decoder cannot.
    bool decode_segments(int index, int count, int packets) {
        return decoder_ && decoder_->decode_segments(index, count, packets);
    }
    int segment() const { return decoder_ ? decoder_->segment() : 0; }

    // Non-empty after the decoder reported damage (not at a clean end).
    const std::string& error() const;

private:
    std::unique_ptr<VorbisDecoder> decoder_;
    float** pending_ = nullptr; // read_s16: the block being handed out
    int pending_frames_ = 0, pending_at_ = 0;
    OggFileInfo info_;
    std::string path_;
};

} // namespace tribbles::audio
