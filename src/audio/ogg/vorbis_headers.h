// Validation of the three Vorbis header packets (identification, comment,
// setup) against the Vorbis I specification, before stb_vorbis sees them.
// Debian 12's stb_vorbis (v1.22) trusts the lengths and counts in these
// headers: a few crafted bytes make it write out of bounds, free garbage,
// dereference NULL or loop for minutes (CVE-2023-45675 ... 45682, and the
// size_t-to-int truncations of its setup allocations). Here every length
// and count is checked against the bytes the packet really holds, every
// index against the table it indexes, and every allocation the decoder will
// size from a header field against a fixed budget.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tribbles::audio {

struct VorbisStreamInfo {
    int channels = 0;
    int sample_rate = 0;
    int blocksize_short = 0, blocksize_long = 0;
    std::string vendor;
};

// Each returns false with one line in *error (what is wrong, no file name).
bool check_identification_header(const std::vector<std::uint8_t>& packet, VorbisStreamInfo* info, std::string* error);
bool check_comment_header(const std::vector<std::uint8_t>& packet, VorbisStreamInfo* info, std::string* error);
bool check_setup_header(const std::vector<std::uint8_t>& packet, int channels, std::string* error);

// Limits beyond the specification's field widths, chosen far above what any
// encoder writes and low enough that the decoder's setup memory stays under
// a few hundred MiB whatever the header says.
constexpr int kMaxChannels = 8;
constexpr int kMinSampleRate = 8000, kMaxSampleRate = 192000;
constexpr std::size_t kMaxCommentPacket = 8u << 20; // cover art in comments fits
constexpr std::size_t kMaxSetupPacket = 1u << 20;
constexpr std::uint64_t kMaxCodebookEntries = 1u << 24;   // summed over all codebooks
constexpr std::uint64_t kMaxCodebookScalars = 1u << 22;   // entries * dimensions, summed, for VQ books
constexpr int kMaxFloor1Values = 65;                      // what libvorbis accepts

} // namespace tribbles::audio
