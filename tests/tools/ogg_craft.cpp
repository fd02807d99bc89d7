#include "ogg_craft.h"

#include <cstdio>
#include <cstring>

#include "audio/ogg/ogg_guard.h"

namespace tribbles::testing {

Bytes read_bytes(const std::string& path) {
    Bytes b;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return b;
    std::uint8_t buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) b.insert(b.end(), buf, buf + n);
    std::fclose(f);
    return b;
}

bool write_bytes(const std::string& path, const Bytes& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    const bool ok = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    return std::fclose(f) == 0 && ok;
}

static std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

void put32(Bytes& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
}

std::vector<OggPage> parse_pages(const Bytes& f) {
    std::vector<OggPage> pages;
    std::size_t at = 0;
    while (at + 27 <= f.size() && std::memcmp(&f[at], "OggS", 4) == 0) {
        OggPage p;
        p.flags = f[at + 5];
        p.granule = std::int64_t(std::uint64_t(le32(&f[at + 6])) | std::uint64_t(le32(&f[at + 10])) << 32);
        p.serial = le32(&f[at + 14]);
        p.sequence = le32(&f[at + 18]);
        const std::size_t nseg = f[at + 26];
        if (at + 27 + nseg > f.size()) break;
        p.segments.assign(f.begin() + std::ptrdiff_t(at + 27), f.begin() + std::ptrdiff_t(at + 27 + nseg));
        std::size_t body = 0;
        for (std::uint8_t s : p.segments) body += s;
        if (at + 27 + nseg + body > f.size()) break;
        p.body.assign(f.begin() + std::ptrdiff_t(at + 27 + nseg), f.begin() + std::ptrdiff_t(at + 27 + nseg + body));
        pages.push_back(std::move(p));
        at += 27 + nseg + body;
    }
    return pages;
}

Bytes serialize(std::vector<OggPage> pages) {
    Bytes out;
    for (std::size_t i = 0; i < pages.size(); ++i) {
        OggPage& p = pages[i];
        p.sequence = std::uint32_t(i);
        Bytes h(27, 0);
        std::memcpy(h.data(), "OggS", 4);
        h[5] = p.flags;
        put32(h, 6, std::uint32_t(std::uint64_t(p.granule)));
        put32(h, 10, std::uint32_t(std::uint64_t(p.granule) >> 32));
        put32(h, 14, p.serial);
        put32(h, 18, p.sequence);
        h[26] = std::uint8_t(p.segments.size());
        h.insert(h.end(), p.segments.begin(), p.segments.end());
        h.insert(h.end(), p.body.begin(), p.body.end());
        const std::uint32_t crc = audio::ogg_crc(0, h.data(), h.size());
        put32(h, 22, crc);
        out.insert(out.end(), h.begin(), h.end());
    }
    return out;
}

OggParts split(const Bytes& file) {
    OggParts parts;
    const std::vector<OggPage> pages = parse_pages(file);
    Bytes* packets[3] = {&parts.ident, &parts.comment, &parts.setup};
    int complete = 0;
    std::size_t i = 0;
    for (; i < pages.size() && complete < 3; ++i) {
        std::size_t at = 0;
        for (std::uint8_t s : pages[i].segments) {
            if (complete == 3) break;
            packets[complete]->insert(packets[complete]->end(), pages[i].body.begin() + std::ptrdiff_t(at),
                                      pages[i].body.begin() + std::ptrdiff_t(at + s));
            at += s;
            if (s < 255) ++complete;
        }
    }
    parts.audio.assign(pages.begin() + std::ptrdiff_t(i), pages.end());
    return parts;
}

// Appends one packet's lacing and data to the pages, opening new pages as
// the 255-segment limit is reached.
static void add_packet(std::vector<OggPage>& pages, const Bytes& packet, std::uint32_t serial) {
    std::size_t left = packet.size(), at = 0;
    bool first = true;
    for (;;) {
        if (pages.empty() || pages.back().segments.size() == 255) {
            OggPage p;
            p.serial = serial;
            p.granule = 0;
            if (!first) p.flags |= 1; // the packet continues from the previous page
            pages.push_back(p);
        }
        const std::size_t n = left < 255 ? left : 255;
        pages.back().segments.push_back(std::uint8_t(n));
        pages.back().body.insert(pages.back().body.end(), packet.begin() + std::ptrdiff_t(at), packet.begin() + std::ptrdiff_t(at + n));
        at += n;
        left -= n;
        first = false;
        if (n < 255) return;
    }
}

Bytes assemble(const OggParts& parts, int audio_pages) {
    const std::uint32_t serial = parts.audio.empty() ? 1 : parts.audio.front().serial;
    std::vector<OggPage> pages;
    OggPage first;
    first.flags = 2; // beginning of stream
    first.serial = serial;
    pages.push_back(first);
    add_packet(pages, parts.ident, serial);
    OggPage second;
    second.serial = serial;
    pages.push_back(second);
    add_packet(pages, parts.comment, serial);
    add_packet(pages, parts.setup, serial);
    const std::size_t n = audio_pages < 0 ? parts.audio.size() : std::min(parts.audio.size(), std::size_t(audio_pages));
    for (std::size_t i = 0; i < n; ++i) {
        OggPage p = parts.audio[i];
        p.flags &= std::uint8_t(~4);
        if (i + 1 == n) p.flags |= 4; // end of stream
        pages.push_back(p);
    }
    return serialize(pages);
}

BitWriter& BitWriter::put(std::uint32_t value, int bits) {
    for (int i = 0; i < bits; ++i) {
        if (used_ == 8) {
            bytes_.push_back(0);
            used_ = 0;
        }
        bytes_.back() |= std::uint8_t(((value >> i) & 1u) << used_);
        ++used_;
    }
    return *this;
}

} // namespace tribbles::testing
