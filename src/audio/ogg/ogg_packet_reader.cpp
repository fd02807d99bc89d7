#include "audio/ogg/ogg_packet_reader.h"

#include <cstring>

#include "audio/ogg/ogg_guard.h"

namespace tribbles::audio {
namespace {

constexpr std::size_t kPageHeaderBytes = 27;
constexpr std::uint8_t kEndOfStream = 4;

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

} // namespace

OggPacketReader::OggPacketReader(std::FILE* file, const OggFileInfo& info, const std::string& path)
    : file_(file), pages_expected_(info.pages), path_(path) {}

bool OggPacketReader::fail(const std::string& what) {
    if (error_.empty()) error_ = path_ + ": " + what + " (page " + std::to_string(page_) + ")";
    return false;
}

bool OggPacketReader::read_page() {
    if (page_ >= pages_expected_) return fail("changed while being read: its end page is gone");
    if (std::fread(header_, 1, kPageHeaderBytes, file_) != kPageHeaderBytes) return fail("is truncated: cut short while being read");
    if (std::memcmp(header_, "OggS", 4) != 0) return fail("changed while being read: no page where one should start");
    const std::uint32_t serial = le32(header_ + 14);
    if (page_ == 0) serial_ = serial;
    if (serial != serial_ || le32(header_ + 18) != page_) return fail("changed while being read: another stream or page");
    segments_ = header_[26];
    if (std::fread(header_ + kPageHeaderBytes, 1, std::size_t(segments_), file_) != std::size_t(segments_))
        return fail("is truncated: cut short while being read");
    std::size_t body = 0;
    for (int s = 0; s < segments_; ++s) body += header_[kPageHeaderBytes + std::size_t(s)];
    body_.resize(body);
    if (std::fread(body_.data(), 1, body, file_) != body) return fail("is truncated: cut short while being read");
    const std::uint32_t stored_crc = le32(header_ + 22);
    std::memset(header_ + 22, 0, 4);
    const std::uint32_t crc = ogg_crc(ogg_crc(0, header_, kPageHeaderBytes + std::size_t(segments_)), body_.data(), body);
    if (crc != stored_crc) return fail("changed while being read: bad page checksum");
    ended_ = (header_[5] & kEndOfStream) != 0;
    segment_ = 0;
    body_at_ = 0;
    ++page_;
    return true;
}

bool OggPacketReader::next(const std::uint8_t** data, std::size_t* size) {
    packet_.clear();
    for (;;) {
        if (segment_ == segments_) {
            if (ended_ || !read_page()) return false;
            continue;
        }
        const std::size_t start = body_at_;
        std::size_t len = 0;
        bool complete = false;
        while (segment_ < segments_ && !complete) {
            const std::size_t s = header_[kPageHeaderBytes + std::size_t(segment_++)];
            len += s;
            complete = s < 255;
        }
        body_at_ += len;
        if (complete && packet_.empty()) { // the whole packet on this page: no copy
            *data = body_.data() + start;
            *size = len;
            return true;
        }
        packet_.insert(packet_.end(), body_.begin() + std::ptrdiff_t(start), body_.begin() + std::ptrdiff_t(start + len));
        if (complete) {
            *data = packet_.data();
            *size = packet_.size();
            return true;
        }
    }
}

bool OggPacketReader::rewind() {
    page_ = 0;
    segments_ = segment_ = 0;
    ended_ = false;
    error_.clear();
    return std::fseek(file_, 0, SEEK_SET) == 0 || fail("cannot rewind");
}

} // namespace tribbles::audio
