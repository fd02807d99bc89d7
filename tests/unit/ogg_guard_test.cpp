// The Ogg/Vorbis guard: every kind of bad file is refused with one line
// before stb_vorbis sees it, crafted header values included (the
// CVE-2023-45675..45682 patterns), and whatever it lets through decodes
// without a crash.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstring>
#include <string>

#include "audio/ogg/ogg_guard.h"
#include "audio/track_analysis.h"
#include "audio/vorbis_reader.h"
#include "core/rng.h"
#include "ogg_craft.h"

using namespace tribbles;
using namespace tribbles::audio;
using namespace tribbles::testing;

namespace {

// Opens and checks as the decoder does, then lets go of the file.
bool check_ogg_vorbis_file_for_test(const std::string& path, OggFileInfo* info, std::string* error) {
    std::FILE* f = open_ogg_vorbis_file(path, info, error);
    if (!f) return false;
    std::fclose(f);
    return true;
}

const std::string kTrack = std::string(TRIBBLES_TEST_ASSETS) + "/music/tribble_groove.ogg";

std::string temp_path(const std::string& name) {
    const std::string dir = std::string(TRIBBLES_TEST_OUT) + "/ogg_guard";
    ::mkdir(dir.c_str(), 0755);
    return dir + "/" + name;
}

// Writes the bytes to a file and runs the guard on it.
bool guard(const Bytes& bytes, const std::string& name, std::string* error) {
    const std::string path = temp_path(name);
    EXPECT_TRUE(write_bytes(path, bytes));
    OggFileInfo info;
    return check_ogg_vorbis_file_for_test(path, &info, error);
}

Bytes original() {
    static const Bytes b = read_bytes(kTrack);
    return b;
}

// A short valid file: the track's headers and its first audio pages.
Bytes short_track(const OggParts& parts) { return assemble(parts, 30); }

} // namespace

// The table-sliced CRC against its definition, one bit at a time, for
// every length and alignment around the 8-byte steps, chained or not.
TEST(OggGuard, CrcIsTheOggPolynomialBitByBit) {
    auto bitwise = [](std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            crc ^= std::uint32_t(p[i]) << 24;
            for (int k = 0; k < 8; ++k) crc = (crc << 1) ^ ((crc & 0x80000000u) ? 0x04c11db7u : 0u);
        }
        return crc;
    };
    Rng rng(7);
    std::vector<std::uint8_t> bytes(80);
    for (auto& b : bytes) b = std::uint8_t(rng.below(256));
    for (std::size_t at = 0; at < 8; ++at)
        for (std::size_t n = 0; at + n <= bytes.size(); ++n) {
            ASSERT_EQ(ogg_crc(0, bytes.data() + at, n), bitwise(0, bytes.data() + at, n)) << at << " " << n;
            ASSERT_EQ(ogg_crc(0x1234567u, bytes.data() + at, n), bitwise(0x1234567u, bytes.data() + at, n));
        }
    const std::uint8_t ogg[4] = {'O', 'g', 'g', 'S'};
    EXPECT_EQ(ogg_crc(0, ogg, 4), bitwise(0, ogg, 4));
}

TEST(OggGuard, AcceptsTheDefaultTrack) {
    OggFileInfo info;
    std::string error;
    ASSERT_TRUE(check_ogg_vorbis_file_for_test(kTrack, &info, &error)) << error;
    EXPECT_EQ(info.stream.channels, 2);
    EXPECT_EQ(info.stream.sample_rate, 44100);
    EXPECT_GT(info.pages, 100u);
    EXPECT_NE(info.fingerprint, 0u);
    EXPECT_GT(info.last_granule, 44100 * 90);
}

TEST(OggGuard, ReassembledFilesStillPass) { // the test's own page writer is sound
    std::string error;
    EXPECT_TRUE(guard(assemble(split(original())), "reassembled.ogg", &error)) << error;
    EXPECT_TRUE(guard(short_track(split(original())), "short.ogg", &error)) << error;
}

TEST(OggGuard, RefusesMissingDirectoryAndEmpty) {
    OggFileInfo info;
    std::string error;
    EXPECT_FALSE(check_ogg_vorbis_file_for_test("/nonexistent/track.ogg", &info, &error));
    EXPECT_NE(error.find("No such file"), std::string::npos) << error;
    EXPECT_FALSE(check_ogg_vorbis_file_for_test(TRIBBLES_TEST_OUT, &info, &error));
    EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
    EXPECT_FALSE(guard({}, "empty.ogg", &error));
    EXPECT_NE(error.find("is empty"), std::string::npos) << error;
}

TEST(OggGuard, RefusesRandomBytes) {
    Rng rng(11);
    for (std::size_t size : {1u, 4u, 27u, 100u, 5000u, 200000u}) {
        for (bool ogg_prefix : {false, true}) {
            Bytes b(size);
            for (auto& v : b) v = std::uint8_t(rng.below(256));
            if (ogg_prefix && size >= 4) std::memcpy(b.data(), "OggS", 4);
            std::string error;
            EXPECT_FALSE(guard(b, "random.ogg", &error)) << size;
            EXPECT_EQ(error.find('\n'), std::string::npos);
        }
    }
}

TEST(OggGuard, RefusesEveryTruncation) {
    const Bytes full = short_track(split(original()));
    for (std::size_t cut : {1ul, 10ul, 27ul, 28ul, 57ul, 58ul, 100ul, 1000ul, 3000ul, 4000ul, full.size() / 2, full.size() - 1}) {
        std::string error;
        EXPECT_FALSE(guard(Bytes(full.begin(), full.begin() + std::ptrdiff_t(cut)), "cut.ogg", &error)) << "cut at " << cut;
        if (cut >= 4) {
            EXPECT_NE(error.find("truncated"), std::string::npos) << cut << ": " << error;
        }
    }
    // Cut exactly between two pages: no end-of-stream page.
    const std::vector<OggPage> pages = parse_pages(full);
    std::vector<OggPage> most(pages.begin(), pages.end() - 3);
    std::string error;
    EXPECT_FALSE(guard(serialize(most), "cut_page.ogg", &error));
    EXPECT_NE(error.find("no end page"), std::string::npos) << error;
}

TEST(OggGuard, RefusesEveryCorruptedByte) {
    const Bytes full = short_track(split(original()));
    Rng rng(5);
    for (int i = 0; i < 200; ++i) {
        Bytes b = full;
        const std::size_t at = rng.below(std::uint32_t(b.size()));
        b[at] ^= std::uint8_t(1 + rng.below(255));
        std::string error;
        EXPECT_FALSE(guard(b, "corrupt.ogg", &error)) << "byte " << at;
    }
}

TEST(OggGuard, RefusesChainedAndMultiplexedStreams) {
    const Bytes one = short_track(split(original()));
    Bytes two = one;
    two.insert(two.end(), one.begin(), one.end());
    std::string error;
    EXPECT_FALSE(guard(two, "chained.ogg", &error));
    EXPECT_NE(error.find("chained"), std::string::npos) << error;
}

// Identification header fields out of range, with valid page checksums.
TEST(OggGuard, RefusesAbsurdIdentificationValues) {
    struct Case {
        std::size_t at;
        std::uint8_t value;
        const char* expect;
    };
    const Case cases[] = {
        {11, 0, "channel count 0"},   {11, 200, "channel count 200"}, {28, 0x00, "block sizes"},
        {28, 0xFF, "block sizes"},     {28, 0x6B, "block sizes"},      {29, 0, "framing"},
        {7, 1, "Vorbis version"},      {0, 2, "identification"},
    };
    for (const Case& c : cases) {
        OggParts parts = split(original());
        parts.ident[c.at] = c.value;
        std::string error;
        EXPECT_FALSE(guard(short_track(parts), "ident.ogg", &error)) << c.expect;
        EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    }
    for (std::uint32_t rate : {0u, 7999u, 192001u, 0xFFFFFFFFu}) {
        OggParts parts = split(original());
        put32(parts.ident, 12, rate);
        std::string error;
        EXPECT_FALSE(guard(short_track(parts), "rate.ogg", &error));
        EXPECT_NE(error.find("sample rate"), std::string::npos) << error;
    }
}

// The comment-header patterns behind CVE-2023-45675 ... 45681: lengths and
// counts that do not fit the packet, which stb_vorbis 1.22 trusts.
TEST(OggGuard, RefusesCraftedCommentHeaders) {
    const OggParts base = split(original());
    const std::size_t vendor_at = 7;
    const std::uint32_t vendor_length = base.comment[7] | base.comment[8] << 8 | base.comment[9] << 16 | base.comment[10] << 24;
    const std::size_t count_at = vendor_at + 4 + vendor_length;
    struct Case {
        std::size_t at;
        std::uint32_t value;
        const char* expect;
    };
    const Case cases[] = {
        {vendor_at, 0xFFFFFFFFu, "vendor length"}, // len + 1 == 0: a write before the buffer (45675/45677)
        {vendor_at, 0x7FFFFFFFu, "vendor length"}, // 2 GiB allocation and a 2^31-step loop
        {count_at, 0x7FFFFFFFu, "cannot fit"},     // comment_list allocation fails: NULL freed (45679/45680)
        {count_at, 0x40000000u, "cannot fit"},     // sizeof(char*) * count overflows (45681)
        {count_at, 1000u, "cannot fit"},
        {count_at + 4, 0xFFFFFFFFu, "comment 0 length"}, // len + 1 == 0 (45676)
        {count_at + 4, 0x10000u, "comment 0 length"},
    };
    for (const Case& c : cases) {
        OggParts parts = base;
        put32(parts.comment, c.at, c.value);
        std::string error;
        EXPECT_FALSE(guard(short_track(parts), "comment.ogg", &error)) << c.expect;
        EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    }
    OggParts no_framing = base;
    no_framing.comment.back() = 0;
    std::string error;
    EXPECT_FALSE(guard(short_track(no_framing), "framing.ogg", &error));
    EXPECT_NE(error.find("framing"), std::string::npos) << error;
}

namespace {

// A minimal setup header: `books` codebooks of 2 entries (1 dimension,
// lengths 1 and 1), the first with a vector lookup table unless
// first_lookup is false; one floor 1; one residue whose only book is
// `residue_book`; one mapping; one mode.
Bytes minimal_setup(int books, bool first_lookup, int residue_book, int floor_x = 100, int mode_mapping = 0) {
    BitWriter w;
    for (char c : std::string("\x05vorbis", 7)) w.put(std::uint8_t(c), 8);
    w.put(std::uint32_t(books - 1), 8);
    for (int i = 0; i < books; ++i) {
        w.put(0x564342, 24).put(1, 16).put(2, 24); // sync, dimensions, entries
        w.put(0, 1).put(0, 1).put(0, 5).put(0, 5); // not ordered, not sparse, two 1-bit codewords
        const bool lookup = i == 0 && first_lookup;
        w.put(lookup ? 1 : 0, 4);
        if (lookup) w.put(0, 32).put(0x3f800000, 32).put(0, 4).put(0, 1).put(0, 1).put(1, 1);
    }
    w.put(0, 6).put(0, 16);                               // one time-domain placeholder
    w.put(0, 6).put(1, 16);                               // one floor of type 1
    w.put(1, 5).put(0, 4);                                // one partition of class 0
    w.put(0, 3).put(0, 2).put(0, 8);                      // class 0: 1 dimension, no subclasses, no book
    w.put(0, 2).put(8, 4).put(std::uint32_t(floor_x), 8); // multiplier, 8 range bits, one X value
    w.put(0, 6).put(2, 16).put(0, 24).put(0, 24).put(31, 24).put(0, 6).put(0, 8); // residue 2, classbook 0
    w.put(1, 3).put(0, 1).put(std::uint32_t(residue_book), 8);                    // cascade: pass 0 uses the book
    w.put(0, 6).put(0, 16).put(0, 1).put(0, 1).put(0, 2).put(0, 8).put(0, 8).put(0, 8); // one mapping
    w.put(0, 6).put(0, 1).put(0, 16).put(0, 16).put(std::uint32_t(mode_mapping), 8);   // one mode
    w.put(1, 1);                                                                        // framing
    return w.bytes();
}

} // namespace

TEST(VorbisHeaders, AcceptsAMinimalSetup) {
    std::string error;
    EXPECT_TRUE(check_setup_header(minimal_setup(2, true, 0), 2, &error)) << error;
}

TEST(VorbisHeaders, RefusesCraftedSetups) {
    struct Case {
        Bytes setup;
        const char* expect;
    };
    const Case cases[] = {
        // A residue book without a lookup table: the wild read of CVE-2023-45682.
        {minimal_setup(2, true, 1), "residue book without a vector lookup table"},
        {minimal_setup(2, true, 7), "residue book out of range"},
        {minimal_setup(2, true, 0, 0), "repeated floor point"}, // X = 0 repeats the implicit first point
        {minimal_setup(2, true, 0, 100, 3), "mode mapping out of range"},
    };
    for (const Case& c : cases) {
        std::string error;
        EXPECT_FALSE(check_setup_header(c.setup, 2, &error)) << c.expect;
        EXPECT_NE(error.find(c.expect), std::string::npos) << error;
    }
    // Truncated anywhere: never read past the end.
    const Bytes good = minimal_setup(2, true, 0);
    for (std::size_t n = 7; n < good.size(); ++n) {
        std::string error;
        EXPECT_FALSE(check_setup_header(Bytes(good.begin(), good.begin() + std::ptrdiff_t(n)), 2, &error)) << n;
    }
}

TEST(VorbisHeaders, RefusesHugeCodebooks) {
    // One ordered codebook of 2^24 - 1 entries x 65535 dimensions with a
    // vector table: stb_vorbis would size entries * dimensions floats in an
    // int (stb issue #1947); here the size is refused before the table is read.
    BitWriter w;
    for (char c : std::string("\x05vorbis", 7)) w.put(std::uint8_t(c), 8);
    w.put(0, 8).put(0x564342, 24).put(65535, 16).put(0xFFFFFF, 24);
    w.put(1, 1).put(23, 5).put(0xFFFFFF, 24); // ordered: every entry 24 bits long (a valid prefix code)
    w.put(2, 4).put(0, 32).put(0, 32).put(7, 4).put(0, 1);
    std::string error;
    EXPECT_FALSE(check_setup_header(w.bytes(), 2, &error));
    EXPECT_NE(error.find("too large"), std::string::npos) << error;
    // An over-full Huffman tree: three codewords of one bit.
    BitWriter v;
    for (char c : std::string("\x05vorbis", 7)) v.put(std::uint8_t(c), 8);
    v.put(0, 8).put(0x564342, 24).put(1, 16).put(3, 24).put(0, 1).put(0, 1).put(0, 5).put(0, 5).put(0, 5).put(0, 4);
    EXPECT_FALSE(check_setup_header(v.bytes(), 2, &error));
    EXPECT_NE(error.find("over-specified"), std::string::npos) << error;
}

// Whatever the guard lets through, the decoders decode without crashing
// (the fuzz half), and everything else is refused with one line.
TEST(OggGuard, MutatedHeadersNeverCrashTheDecoder) {
    const OggParts base = split(original());
    Rng rng(2024);
    int accepted = 0, refused = 0, decoded = 0;
    for (int i = 0; i < 150; ++i) {
        OggParts parts = base;
        Bytes* packet = i % 3 == 0 ? &parts.ident : i % 3 == 1 ? &parts.comment : &parts.setup;
        const int edits = 1 + int(rng.below(4));
        for (int e = 0; e < edits; ++e) (*packet)[7 + rng.below(std::uint32_t(packet->size() - 7))] ^= std::uint8_t(1u << rng.below(8));
        const std::string path = temp_path("mutated.ogg");
        ASSERT_TRUE(write_bytes(path, assemble(parts, 20)));
        // Both decoders: libavcodec (where the build has FFmpeg) and stb_vorbis.
        for (VorbisDecoderKind kind : {VorbisDecoderKind::fastest, VorbisDecoderKind::stb_vorbis}) {
            VorbisReader reader;
            std::string error;
            if (!reader.open(path, &error, kind)) {
                ++refused;
                EXPECT_EQ(error.find('\n'), std::string::npos);
                continue;
            }
            ++accepted;
            float** block = nullptr;
            std::int64_t frames = 0;
            while (const int n = reader.read_planar(&block)) {
                frames += n;
                ASSERT_LT(frames, 44100 * 60) << "decoding does not end";
            }
            decoded += frames > 0;
        }
    }
    std::printf("  mutated headers: %d refused, %d accepted (%d gave samples)\n", refused, accepted, decoded);
    // Both halves must run: a guard that refused everything would leave the
    // decoder untested, one that refused nothing would guard nothing.
    EXPECT_GT(refused, 0);
    EXPECT_GE(accepted, 10);
    EXPECT_GT(decoded, 0);
}

TEST(TrackAnalysis, DamagedFilesAreReportedNotAnalysed) {
    BeatTrack track;
    AnalysisReport report;
    std::string error;
    EXPECT_FALSE(analyze_file("/nonexistent.ogg", &track, &report, &error));
    EXPECT_FALSE(analyze_file(TRIBBLES_TEST_OUT, &track, &report, &error));
    Bytes cut = original();
    cut.resize(cut.size() / 3);
    ASSERT_TRUE(write_bytes(temp_path("third.ogg"), cut));
    EXPECT_FALSE(analyze_file(temp_path("third.ogg"), &track, &report, &error));
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;
}
