#include "audio/ogg/ogg_guard.h"

#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace tribbles::audio {
namespace {

constexpr std::size_t kPageHeaderBytes = 27;
constexpr std::uint8_t kContinued = 1, kBeginOfStream = 2, kEndOfStream = 4;

// Slicing by 8 (Intel's, for a CRC that shifts left): t[0] is the CRC of
// one byte, t[k] of that byte followed by k zero bytes, so 8 bytes take 8
// lookups and no dependency from byte to byte (4x faster than one table).
using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;
const CrcTables& crc_tables() {
    static const CrcTables tables = [] {
        CrcTables t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t r = i << 24;
            for (int k = 0; k < 8; ++k) r = (r << 1) ^ ((r & 0x80000000u) ? 0x04c11db7u : 0u);
            t[0][i] = r;
        }
        for (std::size_t k = 1; k < 8; ++k)
            for (std::size_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] << 8) ^ t[0][t[k - 1][i] >> 24];
        return t;
    }();
    return tables;
}

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// Reassembles the header packets from page segments.
struct HeaderPackets {
    std::vector<std::uint8_t> packets[3];
    int complete = 0;       // packets finished
    bool open = false;      // a packet continues on the next page
};

} // namespace

std::uint32_t ogg_crc(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
    const CrcTables& t = crc_tables();
    std::size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        const std::uint8_t* p = data + i;
        crc ^= std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
        crc = t[7][crc >> 24] ^ t[6][(crc >> 16) & 0xff] ^ t[5][(crc >> 8) & 0xff] ^ t[4][crc & 0xff] ^ t[3][p[4]] ^
              t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
    }
    for (; i < size; ++i) crc = (crc << 8) ^ t[0][((crc >> 24) ^ data[i]) & 0xff];
    return crc;
}

std::FILE* open_ogg_vorbis_file(const std::string& path, OggFileInfo* info, std::string* error) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) {
        *error = path + ": " + std::strerror(errno);
        return nullptr;
    }
    if (S_ISDIR(st.st_mode)) {
        *error = path + ": is a directory, not an OGG file";
        return nullptr;
    }
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        *error = path + ": " + std::strerror(errno);
        return nullptr;
    }
    if (!check_ogg_vorbis_stream(file.get(), path, info, error)) return nullptr;
    if (std::fseek(file.get(), 0, SEEK_SET) != 0) {
        *error = path + ": cannot rewind: " + std::strerror(errno);
        return nullptr;
    }
    return file.release();
}

bool check_ogg_vorbis_stream(std::FILE* f, const std::string& path, OggFileInfo* info, std::string* error) {
    auto fail = [&](const std::string& what) {
        *error = path + ": " + what;
        return false;
    };
    // The stream as it is now: fstat of the open file, not a second lookup
    // of the path (which could name another file by then).
    struct stat st;
    if (::fstat(fileno(f), &st) != 0) return fail(std::strerror(errno));
    if (S_ISDIR(st.st_mode)) return fail("is a directory, not an OGG file");
    if (!S_ISREG(st.st_mode)) return fail("is not a regular file");
    if (st.st_size == 0) return fail("is empty");
    *info = OggFileInfo{};
    info->file_bytes = std::uint64_t(st.st_size);

    HeaderPackets headers;
    std::vector<std::uint8_t> buffer(64 * 1024);
    std::uint8_t header[kPageHeaderBytes + 255];
    std::uint64_t offset = 0;
    std::uint32_t serial = 0;
    bool ended = false;
    std::uint64_t fingerprint = 0xcbf29ce484222325ull;
    for (std::uint64_t page = 0;; ++page) {
        const std::size_t got = std::fread(header, 1, kPageHeaderBytes, f);
        if (got == 0 && std::feof(f)) break;
        if (page == 0 && (got < 4 || std::memcmp(header, "OggS", 4) != 0)) return fail("is not an OGG file");
        const std::string where = " (page " + std::to_string(page) + " at byte " + std::to_string(offset) + ")";
        if (ended) return fail("has data after the end of its stream" + where + ": chained streams are not supported");
        if (got < kPageHeaderBytes) return fail("is truncated" + where);
        if (std::memcmp(header, "OggS", 4) != 0) return fail("is corrupted: no page where one should start" + where);
        if (header[4] != 0) return fail("has an unknown Ogg version" + where);
        const std::uint8_t flags = header[5];
        const std::int64_t granule = std::int64_t(std::uint64_t(le32(header + 6)) | std::uint64_t(le32(header + 10)) << 32);
        const std::uint32_t page_serial = le32(header + 14), sequence = le32(header + 18), stored_crc = le32(header + 22);
        const int segments = header[26];
        if (std::fread(header + kPageHeaderBytes, 1, std::size_t(segments), f) != std::size_t(segments))
            return fail("is truncated" + where);
        std::size_t body = 0;
        for (int s = 0; s < segments; ++s) body += header[kPageHeaderBytes + s];

        if (page == 0) {
            serial = page_serial;
            if (!(flags & kBeginOfStream)) return fail("does not begin an Ogg stream" + where);
        } else if (page_serial != serial) {
            return fail("holds more than one logical stream" + where + ": multiplexed or chained files are not supported");
        } else if (flags & kBeginOfStream) {
            return fail("begins its stream twice" + where);
        }
        if (sequence != page) return fail("is corrupted: page " + std::to_string(page) + " carries sequence number " +
                                          std::to_string(sequence) + " (pages missing or out of order)");

        // CRC over the page with its CRC field zeroed, body streamed through.
        std::uint8_t zeroed[kPageHeaderBytes + 255];
        std::memcpy(zeroed, header, kPageHeaderBytes + std::size_t(segments));
        std::memset(zeroed + 22, 0, 4);
        std::uint32_t crc = ogg_crc(0, zeroed, kPageHeaderBytes + std::size_t(segments));
        const bool in_headers = headers.complete < 3;
        std::vector<std::uint8_t> page_body;
        for (std::size_t left = body; left > 0;) {
            const std::size_t n = std::min(left, buffer.size());
            if (std::fread(buffer.data(), 1, n, f) != n) return fail("is truncated" + where);
            crc = ogg_crc(crc, buffer.data(), n);
            if (in_headers) page_body.insert(page_body.end(), buffer.begin(), buffer.begin() + std::ptrdiff_t(n));
            left -= n;
        }
        if (crc != stored_crc) return fail("is corrupted: bad page checksum" + where);
        for (std::uint64_t word : {std::uint64_t(crc), std::uint64_t(body)})
            for (int k = 0; k < 8; ++k) fingerprint = (fingerprint ^ ((word >> (8 * k)) & 0xff)) * 0x100000001b3ull;

        if (in_headers) {
            // The identification header must be alone on the first page
            // (one 30-byte segment), as stb_vorbis also insists.
            if (page == 0 && (segments != 1 || header[kPageHeaderBytes] != 30))
                return fail("is not Ogg Vorbis: the first page holds no Vorbis identification header");
            if (bool(flags & kContinued) != headers.open) return fail("is corrupted: broken packet continuation" + where);
            std::size_t at = 0;
            for (int s = 0; s < segments && headers.complete < 3; ++s) {
                const std::size_t len = header[kPageHeaderBytes + s];
                std::vector<std::uint8_t>& packet = headers.packets[headers.complete];
                packet.insert(packet.end(), page_body.begin() + std::ptrdiff_t(at), page_body.begin() + std::ptrdiff_t(at + len));
                at += len;
                const std::size_t limit = headers.complete == 1 ? kMaxCommentPacket : kMaxSetupPacket;
                if (packet.size() > limit) return fail("has an oversized Vorbis header packet" + where);
                headers.open = len == 255;
                if (!headers.open) {
                    std::string why;
                    VorbisStreamInfo& s_info = info->stream;
                    const bool ok = headers.complete == 0   ? check_identification_header(packet, &s_info, &why)
                                    : headers.complete == 1 ? check_comment_header(packet, &s_info, &why)
                                                            : check_setup_header(packet, s_info.channels, &why);
                    if (!ok) return fail("is not a valid Ogg Vorbis file: " + why);
                    packet.clear();
                    packet.shrink_to_fit();
                    ++headers.complete;
                }
            }
        }
        if (granule >= 0) info->last_granule = granule;
        if (flags & kEndOfStream) ended = true;
        offset += kPageHeaderBytes + std::size_t(segments) + body;
        info->pages = page + 1;
    }
    if (headers.complete < 3) return fail(offset == 0 ? "is empty" : "is truncated: its Vorbis headers are incomplete");
    if (!ended) return fail("is truncated: its stream has no end page");
    info->fingerprint = fingerprint;
    return true;
}

} // namespace tribbles::audio
