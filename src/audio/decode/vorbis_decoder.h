// The Vorbis decoders behind VorbisReader, each reading an open file that
// the guard (ogg/ogg_guard.h) has checked, through stdio (never a memory
// mapping, which a file truncated meanwhile turns into a SIGBUS):
//  - FFmpeg's libavcodec, where the build has FFmpeg (TRIBBLES_VIDEO=ON, the
//    default): about twice as fast as stb_vorbis, fed packet by packet by
//    ogg/ogg_packet_reader.h, which checks every page again as it reads it.
//  - stb_vorbis otherwise (Debian builds it into libstb).
// Both give the same frames, the same samples within float rounding (~1e-6
// of full scale) and the same beats.
#pragma once
#include <cstdio>
#include <memory>
#include <string>

namespace tribbles::audio {

struct OggFileInfo;

enum class VorbisDecoderKind {
    fastest,    // libavcodec where the build has it, else stb_vorbis
    stb_vorbis,
};

class VorbisDecoder {
public:
    virtual ~VorbisDecoder() = default;
    // The next block, planar: (*channels)[c][i] for i < the returned frame
    // count, valid until the next call. 0 at the end of the track or on an
    // error (error() then says which, in one line).
    virtual int next_block(float*** channels) = 0;
    // Back to the first sample (and no longer by segments).
    virtual bool restart() = 0;
    // From here on decode only the segments s (of `packets` audio packets
    // each, counted from the first) with s % count == index, each begun one
    // packet early: that packet is decoded only for the overlap the
    // segment's first one needs, so each segment's samples are exactly
    // those of decoding the whole track. The last block of the track is not
    // cut at the end page's granule: the caller counts. False where the
    // decoder cannot (stb_vorbis).
    virtual bool decode_segments(int /*index*/, int /*count*/, int /*packets*/) { return false; }
    // The segment of the block last given: 0 when not by segments.
    virtual int segment() const { return 0; }
    virtual const char* name() const = 0;
    const std::string& error() const { return error_; }

protected:
    std::string error_;
};

// Takes `file` (checked, at its start) and closes it; null with one line in
// *error where the decoder refuses the stream.
std::unique_ptr<VorbisDecoder> open_vorbis_decoder(std::FILE* file, const OggFileInfo& info, const std::string& path,
                                                   VorbisDecoderKind kind, std::string* error);

std::unique_ptr<VorbisDecoder> open_stb_vorbis_decoder(std::FILE* file, const OggFileInfo& info, const std::string& path,
                                                       std::string* error);
// Null without FFmpeg in the build (*error says so).
std::unique_ptr<VorbisDecoder> open_av_vorbis_decoder(std::FILE* file, const OggFileInfo& info, const std::string& path,
                                                      std::string* error);

} // namespace tribbles::audio
