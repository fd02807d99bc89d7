// The packets of a checked Ogg Vorbis file (ogg_guard.h), read page by page
// with fread: memory is one page and one packet, whatever the file's
// length. Every page is checked again as it is read (capture pattern,
// serial, sequence, CRC), so a file changed or cut short after the guard
// passed it is an error, never bytes the guard did not see (nor, as with a
// memory mapping of a file truncated meanwhile, a SIGBUS).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace tribbles::audio {

struct OggFileInfo;

class OggPacketReader {
public:
    // `file` is read from its start; it stays the caller's.
    OggPacketReader(std::FILE* file, const OggFileInfo& info, const std::string& path);

    // The next packet: false at the end of the stream or on an error (then
    // error() is non-empty). The bytes stay valid until the next call.
    bool next(const std::uint8_t** data, std::size_t* size);
    // Back to the first packet.
    bool rewind();
    const std::string& error() const { return error_; }

private:
    bool read_page();
    bool fail(const std::string& what);

    std::FILE* file_;
    std::uint32_t serial_ = 0;
    std::uint64_t pages_expected_, page_ = 0;
    std::string path_, error_;
    std::uint8_t header_[27 + 255];
    std::vector<std::uint8_t> body_, packet_;
    int segments_ = 0, segment_ = 0; // segments on the page held, the next one to take
    std::size_t body_at_ = 0;        // offset in body_ of the next segment
    bool ended_ = false;
};

} // namespace tribbles::audio
