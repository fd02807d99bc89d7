#include "audio/ogg/vorbis_headers.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tribbles::audio {
namespace {

bool fail(std::string* error, const std::string& message) {
    *error = message;
    return false;
}

bool has_signature(const std::vector<std::uint8_t>& p, std::uint8_t type) {
    return p.size() >= 7 && p[0] == type && std::memcmp(p.data() + 1, "vorbis", 6) == 0;
}

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// Reads the setup header's bit fields: least significant bit first, as the
// Vorbis packing specifies. Reading past the end fails (and stays failed).
class BitReader {
public:
    explicit BitReader(const std::vector<std::uint8_t>& data) : data_(data) {}
    bool read(int bits, std::uint32_t* out) {
        if (bits_left() < std::uint64_t(bits)) return ok_ = false;
        std::uint32_t v = 0;
        for (int i = 0; i < bits; ++i, ++pos_) v |= std::uint32_t((data_[pos_ >> 3] >> (pos_ & 7)) & 1u) << i;
        *out = v;
        return true;
    }
    std::uint64_t bits_left() const { return std::uint64_t(data_.size()) * 8 - pos_; }
    void skip_bytes(std::size_t n) { pos_ += n * 8; }

private:
    const std::vector<std::uint8_t>& data_;
    std::uint64_t pos_ = 0;
    bool ok_ = true;
};

// Number of bits needed to hold v (the spec's ilog): ilog(0) = 0.
int ilog(std::uint32_t v) {
    int n = 0;
    while (v) ++n, v >>= 1;
    return n;
}

// r^d, saturating just above `limit`.
std::uint64_t power_capped(std::uint64_t r, std::uint64_t d, std::uint64_t limit) {
    std::uint64_t p = 1;
    for (std::uint64_t i = 0; i < d && p <= limit; ++i) p *= r;
    return p;
}

// The spec's lookup1_values: the largest r with r^dimensions <= entries.
std::uint64_t lookup1_values(std::uint64_t entries, std::uint64_t dimensions) {
    std::uint64_t r = std::uint64_t(std::pow(double(entries), 1.0 / double(dimensions)));
    while (r > 1 && power_capped(r, dimensions, entries) > entries) --r;
    while (power_capped(r + 1, dimensions, entries) <= entries) ++r;
    return std::max<std::uint64_t>(r, 1);
}

struct Codebook {
    std::uint32_t dimensions = 0, entries = 0, lookup_type = 0;
};

} // namespace

bool check_identification_header(const std::vector<std::uint8_t>& p, VorbisStreamInfo* info, std::string* error) {
    if (p.size() != 30 || !has_signature(p, 1)) return fail(error, "the first packet is not a Vorbis identification header");
    if (le32(&p[7]) != 0) return fail(error, "unsupported Vorbis version " + std::to_string(le32(&p[7])));
    const int channels = p[11];
    const std::uint32_t rate = le32(&p[12]);
    if (channels < 1 || channels > kMaxChannels)
        return fail(error, "absurd channel count " + std::to_string(channels) + " (1.." + std::to_string(kMaxChannels) + ")");
    if (rate < std::uint32_t(kMinSampleRate) || rate > std::uint32_t(kMaxSampleRate))
        return fail(error, "absurd sample rate " + std::to_string(rate) + " Hz");
    const int log0 = p[28] & 15, log1 = p[28] >> 4;
    if (log0 < 6 || log1 > 13 || log0 > log1) return fail(error, "invalid Vorbis block sizes");
    if (!(p[29] & 1)) return fail(error, "identification header without framing bit");
    info->channels = channels;
    info->sample_rate = int(rate);
    info->blocksize_short = 1 << log0;
    info->blocksize_long = 1 << log1;
    return true;
}

bool check_comment_header(const std::vector<std::uint8_t>& p, VorbisStreamInfo* info, std::string* error) {
    if (!has_signature(p, 3)) return fail(error, "the second packet is not a Vorbis comment header");
    if (p.size() > kMaxCommentPacket) return fail(error, "comment header larger than 8 MiB");
    // Every length and count is checked against what is left of the packet
    // before it is used: a length of 0xFFFFFFFF (CVE-2023-45675/45676/45677)
    // or a count of 2^31 (45678..45681) is refused here.
    std::size_t pos = 7;
    auto left = [&]() { return p.size() - pos; };
    if (left() < 4) return fail(error, "comment header truncated before the vendor length");
    const std::uint32_t vendor_length = le32(&p[pos]);
    pos += 4;
    if (vendor_length > left()) return fail(error, "comment header: vendor length " + std::to_string(vendor_length) +
                                                      " exceeds the " + std::to_string(left()) + " bytes left");
    info->vendor.assign(reinterpret_cast<const char*>(&p[pos]), std::min<std::size_t>(vendor_length, 200));
    pos += vendor_length;
    if (left() < 4) return fail(error, "comment header truncated before the comment count");
    const std::uint32_t count = le32(&p[pos]);
    pos += 4;
    if (count > left() / 4) return fail(error, "comment header: " + std::to_string(count) + " comments cannot fit in " +
                                                 std::to_string(left()) + " bytes");
    for (std::uint32_t i = 0; i < count; ++i) {
        if (left() < 4) return fail(error, "comment header truncated in comment " + std::to_string(i));
        const std::uint32_t length = le32(&p[pos]);
        pos += 4;
        if (length > left()) return fail(error, "comment header: comment " + std::to_string(i) + " length " +
                                                  std::to_string(length) + " exceeds the " + std::to_string(left()) + " bytes left");
        pos += length;
    }
    if (left() < 1 || !(p[pos] & 1)) return fail(error, "comment header without framing bit");
    return true;
}

bool check_setup_header(const std::vector<std::uint8_t>& p, int channels, std::string* error) {
    if (!has_signature(p, 5)) return fail(error, "the third packet is not a Vorbis setup header");
    if (p.size() > kMaxSetupPacket) return fail(error, "setup header larger than 1 MiB");
    BitReader bits(p);
    bits.skip_bytes(7);
    std::uint32_t v = 0;
    auto rd = [&](int n) -> std::uint32_t {
        if (!bits.read(n, &v)) throw std::string("setup header truncated");
        return v;
    };
    auto check = [](bool ok, const char* what) {
        if (!ok) throw std::string("setup header: ") + what;
    };
    try {
        // Codebooks.
        const int codebook_count = int(rd(8)) + 1;
        std::vector<Codebook> books(static_cast<std::size_t>(codebook_count));
        std::uint64_t total_entries = 0, total_scalars = 0;
        for (Codebook& c : books) {
            check(rd(24) == 0x564342, "bad codebook sync pattern");
            c.dimensions = rd(16);
            c.entries = rd(24);
            check(c.dimensions > 0 && c.entries > 0, "empty codebook");
            total_entries += c.entries;
            check(total_entries <= kMaxCodebookEntries, "codebooks too large");
            // Codeword lengths, with the Kraft sum: an over-full tree has no
            // prefix code (2^32 scale: lengths are at most 31 bits).
            std::uint64_t kraft = 0;
            std::uint32_t used = 0;
            if (rd(1)) { // ordered: runs of entries per length
                std::uint32_t entry = 0, length = rd(5) + 1;
                while (entry < c.entries) {
                    check(length < 32, "codeword length over 31 bits");
                    const std::uint32_t n = rd(ilog(c.entries - entry));
                    check(n <= c.entries - entry, "codebook length runs overflow the entries");
                    entry += n;
                    used += n;
                    kraft += std::uint64_t(n) << (32 - length);
                    ++length;
                }
            } else {
                const bool sparse = rd(1);
                // Each entry takes at least 1 (sparse) or 5 bits: refuse
                // counts the packet cannot hold before looping over them.
                check(bits.bits_left() >= std::uint64_t(c.entries) * (sparse ? 1 : 5), "codebook entries exceed the packet");
                for (std::uint32_t e = 0; e < c.entries; ++e) {
                    if (sparse && !rd(1)) continue;
                    const std::uint32_t length = rd(5) + 1;
                    check(length < 32, "codeword length over 31 bits");
                    ++used;
                    kraft += std::uint64_t(1) << (32 - length);
                }
            }
            check(used > 0, "codebook without a single codeword");
            check(kraft <= (std::uint64_t(1) << 32), "over-specified Huffman tree");
            c.lookup_type = rd(4);
            check(c.lookup_type <= 2, "unknown codebook lookup type");
            if (c.lookup_type > 0) {
                rd(32); // minimum value (float32)
                rd(32); // delta value (float32)
                const std::uint32_t value_bits = rd(4) + 1;
                rd(1); // sequence flag
                // The decoder expands VQ tables to entries * dimensions floats.
                const std::uint64_t scalars = std::uint64_t(c.entries) * c.dimensions;
                total_scalars += scalars;
                check(total_scalars <= kMaxCodebookScalars, "vector codebooks too large");
                const std::uint64_t values = c.lookup_type == 1 ? lookup1_values(c.entries, c.dimensions) : scalars;
                check(bits.bits_left() >= values * value_bits, "codebook lookup table exceeds the packet");
                for (std::uint64_t i = 0; i < values; ++i) rd(int(value_bits));
            }
        }
        // Time-domain transforms: placeholders that must be zero.
        const int times = int(rd(6)) + 1;
        for (int i = 0; i < times; ++i) check(rd(16) == 0, "non-zero time-domain transform");

        // Floors (type 1 only: type 0 predates 2004 and stb_vorbis lacks it).
        const int floor_count = int(rd(6)) + 1;
        for (int i = 0; i < floor_count; ++i) {
            const std::uint32_t type = rd(16);
            check(type != 0, "floor type 0 (pre-2004 Vorbis) is not supported");
            check(type == 1, "unknown floor type");
            const int partitions = int(rd(5));
            std::vector<int> partition_class(static_cast<std::size_t>(partitions));
            int max_class = -1;
            for (int& c : partition_class) max_class = std::max(max_class, c = int(rd(4)));
            std::vector<int> class_dimensions(static_cast<std::size_t>(max_class + 1));
            for (int c = 0; c <= max_class; ++c) {
                class_dimensions[std::size_t(c)] = int(rd(3)) + 1;
                const int subclasses = int(rd(2));
                if (subclasses) check(rd(8) < std::uint32_t(codebook_count), "floor masterbook out of range");
                for (int k = 0; k < (1 << subclasses); ++k) {
                    const int book = int(rd(8)) - 1;
                    check(book < codebook_count, "floor subclass book out of range");
                }
            }
            rd(2); // multiplier
            const int range_bits = int(rd(4));
            std::vector<std::uint32_t> xs = {0, 1u << range_bits};
            for (int c : partition_class)
                for (int k = 0; k < class_dimensions[std::size_t(c)]; ++k) {
                    xs.push_back(rd(range_bits));
                    check(int(xs.size()) <= kMaxFloor1Values, "too many floor points");
                }
            std::sort(xs.begin(), xs.end());
            check(std::adjacent_find(xs.begin(), xs.end()) == xs.end(), "repeated floor point");
        }

        // Residues. Their books decode vectors: a book without a lookup
        // table there is what CVE-2023-45682 read through.
        const int residue_count = int(rd(6)) + 1;
        std::uint64_t class_data = 0;
        for (int i = 0; i < residue_count; ++i) {
            check(rd(16) <= 2, "unknown residue type");
            const std::uint32_t begin = rd(24), end = rd(24);
            check(end >= begin, "residue ends before it begins");
            rd(24); // partition size - 1
            const std::uint32_t classifications = rd(6) + 1;
            const std::uint32_t classbook = rd(8);
            check(classbook < std::uint32_t(codebook_count), "residue classbook out of range");
            const Codebook& cb = books[classbook];
            // classifications^dimensions must not exceed the classbook's
            // entries (each entry spells one classification per dimension).
            check(power_capped(classifications, cb.dimensions, cb.entries) <= cb.entries,
                  "residue classbook too small for its classifications");
            class_data += std::uint64_t(cb.entries) * (cb.dimensions + 8);
            check(class_data <= (std::uint64_t(1) << 26), "residue classification tables too large");
            std::vector<std::uint32_t> cascade(classifications);
            for (std::uint32_t& c : cascade) {
                const std::uint32_t low = rd(3);
                c = rd(1) ? rd(5) * 8 + low : low;
            }
            for (std::uint32_t c : cascade)
                for (int k = 0; k < 8; ++k)
                    if (c & (1u << k)) {
                        const std::uint32_t book = rd(8);
                        check(book < std::uint32_t(codebook_count), "residue book out of range");
                        check(books[book].lookup_type != 0, "residue book without a vector lookup table");
                    }
        }

        // Mappings.
        const int mapping_count = int(rd(6)) + 1;
        for (int i = 0; i < mapping_count; ++i) {
            check(rd(16) == 0, "unknown mapping type");
            const int submaps = rd(1) ? int(rd(4)) + 1 : 1;
            if (rd(1)) {
                const int steps = int(rd(8)) + 1;
                check(steps <= channels, "more coupling steps than channels");
                const int width = ilog(std::uint32_t(channels - 1));
                for (int s = 0; s < steps; ++s) {
                    const std::uint32_t magnitude = rd(width), angle = rd(width);
                    check(magnitude < std::uint32_t(channels) && angle < std::uint32_t(channels) && magnitude != angle,
                          "bad channel coupling");
                }
            }
            check(rd(2) == 0, "reserved mapping bits set");
            if (submaps > 1)
                for (int c = 0; c < channels; ++c) check(int(rd(4)) < submaps, "channel multiplex out of range");
            for (int s = 0; s < submaps; ++s) {
                rd(8);
                check(rd(8) < std::uint32_t(floor_count), "mapping floor out of range");
                check(rd(8) < std::uint32_t(residue_count), "mapping residue out of range");
            }
        }

        // Modes.
        const int mode_count = int(rd(6)) + 1;
        for (int i = 0; i < mode_count; ++i) {
            rd(1); // block flag
            check(rd(16) == 0, "unknown window type");
            check(rd(16) == 0, "unknown transform type");
            check(rd(8) < std::uint32_t(mapping_count), "mode mapping out of range");
        }
        check(rd(1) == 1, "setup header without framing bit");
    } catch (const std::string& message) {
        return fail(error, message);
    }
    return true;
}

} // namespace tribbles::audio
