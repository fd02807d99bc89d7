// The gate every OGG file passes before stb_vorbis opens it: one streaming
// pass over the whole file that checks the Ogg page structure (capture
// pattern, version, CRC-32 of every page, one logical stream, page sequence
// without gaps, begin and end of stream) and reassembles and validates the
// three Vorbis header packets (vorbis_headers.h). Memory: 64 KiB of reading
// buffer plus the header packets, whatever the file's length.
// Truncated, corrupted, chained or crafted files are refused with one line
// saying what is wrong.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "audio/ogg/vorbis_headers.h"

namespace tribbles::audio {

struct OggFileInfo {
    VorbisStreamInfo stream;
    std::uint64_t file_bytes = 0;
    std::uint64_t pages = 0;
    std::int64_t last_granule = -1; // sample frames at the end (the Vorbis granule position)
    std::uint64_t fingerprint = 0;  // FNV-1a of every page's checksum and length: names the content
};

// Checks an open file from its current position (the start); `path` names it
// in the message. On failure returns false with one line in *error.
bool check_ogg_vorbis_stream(std::FILE* file, const std::string& path, OggFileInfo* info, std::string* error);

// Opens `path`, checks it, and returns it rewound for the decoder, or null
// with one line in *error. The file checked is the file decoded: it is
// opened once.
std::FILE* open_ogg_vorbis_file(const std::string& path, OggFileInfo* info, std::string* error);

// The Ogg CRC-32 (polynomial 0x04c11db7, no reflection, zero initial value).
std::uint32_t ogg_crc(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

} // namespace tribbles::audio
