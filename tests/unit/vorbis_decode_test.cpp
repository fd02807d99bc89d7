// The decoders behind VorbisReader (decode/vorbis_decoder.h: libavcodec and
// stb_vorbis), its 16-bit mix for playback, the decoding thread of the beat
// analysis (decode_ahead.h), and a file cut short while it is decoded.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "audio/analysis/beat_analyzer.h"
#include "audio/decode/pcm_s16.h"
#include "audio/decode_ahead.h"
#include "audio/track_analysis.h"
#include "audio/vorbis_reader.h"
#include "ogg_craft.h"

using namespace tribbles::audio;
using namespace tribbles::testing;

namespace {

const std::string kTrack = std::string(TRIBBLES_TEST_ASSETS) + "/music/tribble_groove.ogg";

std::string temp_path(const std::string& name) {
    const std::string dir = std::string(TRIBBLES_TEST_OUT) + "/vorbis_decode";
    ::mkdir(dir.c_str(), 0755);
    return dir + "/" + name;
}

// Every sample, interleaved, as the sink was handed them.
struct Samples {
    std::vector<float> interleaved;
    std::int64_t frames = 0;
    void add(const float* const* ch, int n, int channels) {
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < channels; ++c) interleaved.push_back(ch[c][i]);
        frames += n;
    }
};

// threads 0: decoded here; 1 or 2: ahead on that many threads.
Samples decode_with(VorbisDecoderKind kind, int threads, int segment_packets = kSegmentPackets,
                    std::string* decoder = nullptr) {
    VorbisReader reader;
    std::string error;
    EXPECT_TRUE(reader.open(kTrack, &error, kind)) << error;
    if (decoder) *decoder = reader.decoder_name();
    Samples s;
    const PlanarSink sink = [&](const float* const* ch, int n) { s.add(ch, n, reader.channels()); };
    const bool ok = threads == 0 ? decode_here(reader, sink, &error) : decode_ahead(reader, sink, &error, threads, segment_packets);
    EXPECT_TRUE(ok) << error;
    EXPECT_EQ(s.frames, reader.info().last_granule) << "every frame up to the end page's granule";
    return s;
}

} // namespace

TEST(VorbisDecoders, GiveTheSameFramesAndSamples) {
    std::string fast_name, stb_name;
    const Samples fast = decode_with(VorbisDecoderKind::fastest, 0, kSegmentPackets, &fast_name);
    const Samples stb = decode_with(VorbisDecoderKind::stb_vorbis, 0, kSegmentPackets, &stb_name);
    EXPECT_EQ(stb_name, "stb_vorbis");
    ASSERT_EQ(fast.interleaved.size(), stb.interleaved.size());
    double max_diff = 0, sum2 = 0;
    for (std::size_t i = 0; i < fast.interleaved.size(); ++i) {
        max_diff = std::max(max_diff, double(std::fabs(fast.interleaved[i] - stb.interleaved[i])));
        sum2 += double(stb.interleaved[i]) * stb.interleaved[i];
    }
    std::printf("  %s against stb_vorbis: %lld frames, largest difference %.2g (signal rms %.2g)\n", fast_name.c_str(),
                (long long)fast.frames, max_diff, std::sqrt(sum2 / double(stb.interleaved.size())));
    EXPECT_LT(max_diff, 1e-5) << "the same samples within float rounding";
    EXPECT_GT(sum2, 0.0);
}

// One decoding thread, or two taking every other segment, each begun one
// packet early: the seams are exact (segments of 3 packets: ~1400 seams).
TEST(DecodeAhead, GivesExactlyTheSamplesDecodedHere) {
    for (VorbisDecoderKind kind : {VorbisDecoderKind::fastest, VorbisDecoderKind::stb_vorbis}) {
        const Samples here = decode_with(kind, 0);
        const bool segments = kind == VorbisDecoderKind::fastest; // stb_vorbis decodes on one thread
        for (int threads : {1, 2})
            for (int segment_packets : {kSegmentPackets, 3, 1}) {
                if (!segments && segment_packets != kSegmentPackets) continue;
                const Samples ahead = decode_with(kind, threads, segment_packets);
                ASSERT_EQ(here.frames, ahead.frames) << threads << " threads, segments of " << segment_packets;
                EXPECT_TRUE(here.interleaved == ahead.interleaved)
                    << "bit for bit, in the same order: " << threads << " threads, segments of " << segment_packets;
            }
    }
}

TEST(DecodeAhead, TheAnalysisFindsTheBeatsOfDecodingHere) {
    VorbisReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(kTrack, &error)) << error;
    BeatAnalyzer analyzer(reader.sample_rate(), reader.channels());
    ASSERT_TRUE(decode_here(reader, [&](const float* const* ch, int n) { analyzer.push_planar(ch, n); }, &error));
    const BeatTrack here = analyzer.finish();
    BeatTrack ahead;
    AnalysisReport report;
    ASSERT_TRUE(analyze_file(kTrack, &ahead, &report, &error)) << error; // decodes ahead
    EXPECT_GT(here.beats.size(), 100u);
    EXPECT_EQ(here.beats, ahead.beats);
    EXPECT_EQ(here.strength, ahead.strength);
    EXPECT_EQ(here.bpm, ahead.bpm);
}

TEST(VorbisReader, ReadS16IsThePlanarBlocksMixedAcrossBlockEdges) {
    for (int out_channels : {1, 2}) {
        VorbisReader a, b;
        std::string error;
        ASSERT_TRUE(a.open(kTrack, &error) && b.open(kTrack, &error)) << error;
        std::vector<std::int16_t> by_s16, by_block, pcm(2 * 1000);
        while (const int n = a.read_s16(pcm.data(), out_channels, 1000)) // 1000: never a block's length
            by_s16.insert(by_s16.end(), pcm.begin(), pcm.begin() + n * out_channels);
        float** block = nullptr;
        while (const int n = b.read_planar(&block)) {
            std::vector<std::int16_t> part(std::size_t(n * out_channels));
            mix_to_s16(block, b.channels(), 0, n, part.data(), out_channels);
            by_block.insert(by_block.end(), part.begin(), part.end());
        }
        EXPECT_EQ(by_s16.size(), std::size_t(a.info().last_granule * out_channels));
        EXPECT_TRUE(by_s16 == by_block) << out_channels << " channels out";
        ASSERT_TRUE(a.rewind());
        ASSERT_EQ(a.read_s16(pcm.data(), out_channels, 1000), 1000);
        EXPECT_TRUE(std::equal(pcm.begin(), pcm.begin() + 1000 * out_channels, by_s16.begin())) << "rewound to the start";
    }
}

TEST(PcmS16, MixesByChannelPlaceAndClamps) {
    const float mono[3] = {0.5f, 1.5f, -2.0f};
    const float* m[1] = {mono};
    std::int16_t out[6];
    mix_to_s16(m, 1, 0, 3, out, 2);
    EXPECT_EQ(out[0], 16384);
    EXPECT_EQ(out[1], 16384) << "mono into both sides alike";
    EXPECT_EQ(out[2], 32767);
    EXPECT_EQ(out[5], -32768) << "clamped";
    const float left[1] = {0.5f}, right[1] = {-0.25f};
    const float* lr[2] = {left, right};
    mix_to_s16(lr, 2, 0, 1, out, 2);
    EXPECT_EQ(out[0], 16384);
    EXPECT_EQ(out[1], -8192);
    mix_to_s16(lr, 2, 0, 1, out, 1);
    EXPECT_EQ(out[0], 4096) << "mono: the mean";
    // 5.1 (FL C FR RL RR LFE): the centre alone reaches both sides equally,
    // a front-left alone only the left; full scale everywhere stays in range.
    const float zero[1] = {0}, one[1] = {1};
    const float* centre[6] = {zero, one, zero, zero, zero, zero};
    mix_to_s16(centre, 6, 0, 1, out, 2);
    EXPECT_EQ(out[0], out[1]);
    EXPECT_GT(out[0], 0);
    const float* front_left[6] = {one, zero, zero, zero, zero, zero};
    mix_to_s16(front_left, 6, 0, 1, out, 2);
    EXPECT_GT(out[0], 0);
    EXPECT_EQ(out[1], 0);
    const float* all[6] = {one, one, one, one, one, one};
    mix_to_s16(all, 6, 0, 1, out, 2);
    EXPECT_EQ(out[0], 32767);
    EXPECT_EQ(out[1], 32767);
}

// The file shrinks while it is decoded (rewritten or cut by another program):
// the reader reports it in one line and stops, and does not crash (a memory
// mapping of the file, as the reader used before, raised SIGBUS here).
TEST(VorbisReader, AFileCutShortWhileDecodedIsAnErrorNotACrash) {
    const Bytes whole = read_bytes(kTrack);
    for (VorbisDecoderKind kind : {VorbisDecoderKind::fastest, VorbisDecoderKind::stb_vorbis}) {
        const std::string path = temp_path("cut_while_read.ogg");
        ASSERT_TRUE(write_bytes(path, whole));
        VorbisReader reader;
        std::string error;
        ASSERT_TRUE(reader.open(path, &error, kind)) << error;
        float** block = nullptr;
        std::int64_t frames = 0;
        while (frames < reader.sample_rate()) frames += reader.read_planar(&block);
        ASSERT_EQ(::truncate(path.c_str(), off_t(whole.size() / 2)), 0);
        while (const int n = reader.read_planar(&block)) frames += n;
        EXPECT_LT(frames, reader.info().last_granule * 3 / 4) << reader.decoder_name();
        EXPECT_NE(reader.error().find("truncated"), std::string::npos) << reader.decoder_name() << ": " << reader.error();
        EXPECT_EQ(reader.error().find('\n'), std::string::npos);

        // The analysis of such a file fails with that line, caching nothing.
        ASSERT_TRUE(write_bytes(path, whole));
        ASSERT_TRUE(reader.open(path, &error, kind)) << error;
        ASSERT_EQ(::truncate(path.c_str(), off_t(whole.size() / 2)), 0);
        BeatTrack track;
        AnalysisReport report;
        EXPECT_FALSE(analyze_reader(reader, {}, &track, &report, &error));
        EXPECT_NE(error.find("truncated"), std::string::npos) << error;
    }
}

// A byte changed in place after the guard passed the file: libavcodec's
// packet reader checks every page again and stops there (stb_vorbis, which
// checks no page CRC, would decode the changed bytes).
TEST(VorbisReader, APageChangedAfterTheGuardIsAnError) {
    const Bytes whole = read_bytes(kTrack);
    const std::string path = temp_path("changed_while_read.ogg");
    ASSERT_TRUE(write_bytes(path, whole));
    VorbisReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(path, &error)) << error;
    if (std::string(reader.decoder_name()) != "libavcodec") GTEST_SKIP() << "built without FFmpeg";
    Bytes changed = whole;
    changed[changed.size() / 2] ^= 0x40;
    ASSERT_TRUE(write_bytes(path, changed)); // same size, same inode: rewritten in place
    float** block = nullptr;
    std::int64_t frames = 0;
    while (const int n = reader.read_planar(&block)) frames += n;
    EXPECT_LT(frames, reader.info().last_granule * 3 / 4);
    EXPECT_NE(reader.error().find("changed while being read: bad page checksum"), std::string::npos) << reader.error();
}
