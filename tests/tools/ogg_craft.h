// Test helpers that take an Ogg Vorbis file apart into its header packets
// and audio pages and put it back together with valid page checksums, so a
// test can craft header fields (absurd values, CVE-style lengths) that only
// the Vorbis header checks, not the page CRC, can catch.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tribbles::testing {

using Bytes = std::vector<std::uint8_t>;

struct OggPage {
    std::uint8_t flags = 0;
    std::int64_t granule = 0;
    std::uint32_t serial = 0, sequence = 0;
    Bytes segments, body;
};

Bytes read_bytes(const std::string& path);
bool write_bytes(const std::string& path, const Bytes& bytes);

std::vector<OggPage> parse_pages(const Bytes& file);          // stops at the first malformed page
Bytes serialize(std::vector<OggPage> pages);                 // renumbers, recomputes CRCs

struct OggParts {
    Bytes ident, comment, setup;     // the three header packets
    std::vector<OggPage> audio;      // the pages after them
};
OggParts split(const Bytes& file);
// Headers paginated like libvorbis does (identification alone, then
// comment and setup), followed by the first `audio_pages` audio pages (all
// if negative), the last marked end-of-stream.
Bytes assemble(const OggParts& parts, int audio_pages = -1);

// Little-endian 32-bit store, for comment-header lengths and counts.
void put32(Bytes& b, std::size_t at, std::uint32_t v);

// Writes bit fields least significant bit first, as Vorbis packs them.
class BitWriter {
public:
    BitWriter& put(std::uint32_t value, int bits);
    Bytes bytes() const { return bytes_; }

private:
    Bytes bytes_;
    int used_ = 8;
};

} // namespace tribbles::testing
