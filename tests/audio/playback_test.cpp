// Playback reaches the device: with OpenAL Soft's wave backend (ALSOFT_CONF
// names a config with drivers=wave, set by ctest) the player streams the
// default track for a few seconds; the file OpenAL writes must hold
// non-silent audio that lines up, after a fixed delay, with the track as
// decoded here, and the heard position must advance with the wall clock.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "audio/audio_device.h"
#include "audio/music_player.h"
#include "audio/vorbis_reader.h"
#include "ogg_craft.h"

using namespace tribbles::audio;

namespace {

const std::string kTrack = std::string(TRIBBLES_TEST_ASSETS) + "/music/tribble_groove.ogg";

// A WAV file as mono floats (16-bit PCM or 32-bit float, any channel count).
bool read_wav(const std::string& path, std::vector<float>* mono, int* rate) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    std::vector<std::uint8_t> b;
    std::uint8_t buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) b.insert(b.end(), buf, buf + n);
    std::fclose(f);
    if (b.size() < 12 || std::memcmp(b.data(), "RIFF", 4) || std::memcmp(b.data() + 8, "WAVE", 4)) return false;
    auto u16 = [&](std::size_t at) { return unsigned(b[at] | b[at + 1] << 8); };
    auto u32 = [&](std::size_t at) { return std::uint32_t(u16(at) | u16(at + 2) << 16); };
    int channels = 0, bits = 0, format = 0;
    for (std::size_t at = 12; at + 8 <= b.size();) {
        const std::uint32_t size = u32(at + 4);
        if (!std::memcmp(&b[at], "fmt ", 4)) {
            format = int(u16(at + 8));
            channels = int(u16(at + 10));
            *rate = int(u32(at + 12));
            bits = int(u16(at + 22));
            if (format == 0xFFFE && size >= 40) format = int(u16(at + 32)); // extensible: the sub-format
        } else if (!std::memcmp(&b[at], "data", 4) && channels > 0) {
            const std::size_t end = std::min(b.size(), at + 8 + (size ? size : b.size()));
            const std::size_t frame = std::size_t(channels * bits / 8);
            for (std::size_t p = at + 8; p + frame <= end; p += frame) {
                float s = 0;
                for (int c = 0; c < channels; ++c) {
                    const std::size_t q = p + std::size_t(c * bits / 8);
                    if (format == 3 && bits == 32) {
                        float v;
                        std::memcpy(&v, &b[q], 4);
                        s += v;
                    } else if (bits == 16) {
                        s += float(std::int16_t(u16(q))) / 32768.0f;
                    }
                }
                mono->push_back(s / float(channels));
            }
            return true;
        }
        at += 8 + size + (size & 1);
    }
    return false;
}

// Normalised correlation of a[i + lag] with b[i], i < n.
double correlation(const std::vector<float>& a, const std::vector<float>& b, std::size_t lag, std::size_t n) {
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = a[i + lag], y = b[i];
        ab += x * y;
        aa += x * x;
        bb += y * y;
    }
    return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
}

std::vector<float> decimate(const std::vector<float>& x, std::size_t k) {
    std::vector<float> out;
    for (std::size_t i = 0; i + k <= x.size(); i += k) {
        float s = 0;
        for (std::size_t j = 0; j < k; ++j) s += x[i + j];
        out.push_back(s / float(k));
    }
    return out;
}

} // namespace

TEST(Playback, ReachesTheDeviceInSyncWithTheTrack) {
    ASSERT_NE(std::getenv("ALSOFT_CONF"), nullptr) << "ctest sets ALSOFT_CONF to a wave-backend config";
    const std::string wav = TRIBBLES_TEST_WAV;
    std::remove(wav.c_str());
    {
        AudioDevice device;
        std::string error;
        ASSERT_TRUE(device.open(&error)) << error;
        EXPECT_FALSE(device.name.empty());
        VorbisReader reader;
        ASSERT_TRUE(reader.open(kTrack, &error)) << error;
        MusicPlayer player;
        ASSERT_TRUE(player.start(&reader, &device, MusicPlayerDesc{}, &error)) << error;
        const auto start = std::chrono::steady_clock::now();
        double wall = 0, heard = 0;
        while (wall < 2.5) {
            std::this_thread::sleep_for(std::chrono::milliseconds(15));
            player.update();
            heard = player.heard_seconds();
            wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        std::printf("  after %.3f s of wall time the listener hears %.3f s (latency %.1f ms)\n", wall, heard,
                    1000 * player.latency_seconds());
        EXPECT_NEAR(heard, wall, 0.35) << "the heard position follows the wall clock";
        EXPECT_GE(player.latency_seconds(), 0.0);
        EXPECT_LT(player.latency_seconds(), 0.5);
        player.stop();
    } // closing the device finishes the wave file

    std::vector<float> out;
    int rate = 0;
    ASSERT_TRUE(read_wav(wav, &out, &rate)) << wav;
    ASSERT_EQ(rate, 44100) << "the wave backend mixes at 44.1 kHz, as the track is";
    ASSERT_GT(out.size(), std::size_t(rate * 2));
    double energy = 0;
    for (float v : out) energy += double(v) * v;
    EXPECT_GT(std::sqrt(energy / double(out.size())), 0.01) << "the device received silence";

    // The track as decoded here, mixed to mono.
    VorbisReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(kTrack, &error)) << error;
    std::vector<float> track;
    std::vector<std::int16_t> pcm(2 * 4096);
    while (track.size() < std::size_t(rate * 3)) {
        const int n = reader.read_s16(pcm.data(), 2, 4096);
        ASSERT_GT(n, 0);
        for (int i = 0; i < n; ++i) track.push_back((pcm[std::size_t(2 * i)] + pcm[std::size_t(2 * i + 1)]) / 65536.0f);
    }
    // The output is the track delayed by however long the device ran before
    // the music started: find that delay coarsely (1/8 rate), then exactly.
    const std::size_t k = 8, window = std::size_t(rate) * 3 / 2;
    const std::vector<float> out8 = decimate(out, k), track8 = decimate(track, k);
    const std::size_t max_lag = std::min(out8.size() - window / k, std::size_t(rate / 2) / k);
    double best = -1;
    std::size_t lag = 0;
    for (std::size_t l = 0; l < max_lag; ++l) {
        const double c = correlation(out8, track8, l, window / k);
        if (c > best) best = c, lag = l;
    }
    std::size_t exact = lag * k;
    best = -1;
    for (std::size_t l = lag * k > k ? lag * k - k : 0; l < lag * k + k && l + window < out.size(); ++l) {
        const double c = correlation(out, track, l, window);
        if (c > best) best = c, exact = l;
    }
    std::printf("  device output = the track delayed by %.1f ms, correlation %.4f\n", 1000.0 * double(exact) / rate, best);
    EXPECT_GT(best, 0.95) << "the audio written is not the track";
}

// Looping: a short track (the default track's first pages) plays on past its
// end without a gap, and the heard position wraps to its start.
TEST(Playback, LoopsSeamlessly) {
    using namespace tribbles::testing;
    const std::string short_path = std::string(TRIBBLES_TEST_WAV) + ".short.ogg";
    ASSERT_TRUE(write_bytes(short_path, assemble(split(read_bytes(kTrack)), 8)));
    std::vector<float> track;
    {
        VorbisReader reader;
        std::string error;
        ASSERT_TRUE(reader.open(short_path, &error)) << error;
        std::vector<std::int16_t> pcm(2 * 4096);
        while (const int n = reader.read_s16(pcm.data(), 2, 4096))
            for (int i = 0; i < n; ++i) track.push_back((pcm[std::size_t(2 * i)] + pcm[std::size_t(2 * i + 1)]) / 65536.0f);
    }
    const double duration = double(track.size()) / 44100;
    ASSERT_GT(duration, 1.0);
    ASSERT_LT(duration, 4.0);
    const std::string wav = TRIBBLES_TEST_WAV;
    std::remove(wav.c_str());
    double last_heard = 0;
    bool wrapped = false;
    {
        AudioDevice device;
        std::string error;
        ASSERT_TRUE(device.open(&error)) << error;
        VorbisReader reader;
        ASSERT_TRUE(reader.open(short_path, &error)) << error;
        MusicPlayer player;
        MusicPlayerDesc desc;
        desc.loop = true;
        ASSERT_TRUE(player.start(&reader, &device, desc, &error)) << error;
        const auto start = std::chrono::steady_clock::now();
        for (double wall = 0; wall < duration + 1.0;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(15));
            player.update();
            const double heard = player.heard_seconds();
            EXPECT_LT(heard, duration + 1e-6);
            if (heard < last_heard - duration / 2) wrapped = true;
            last_heard = heard;
            EXPECT_FALSE(player.finished());
            wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        player.stop();
    }
    EXPECT_TRUE(wrapped) << "the heard position never went back to the start";
    std::vector<float> out;
    int rate = 0;
    ASSERT_TRUE(read_wav(wav, &out, &rate));
    // Find where the music starts in the output, then compare the output one
    // track length later with the track's beginning: the loop's second pass.
    const std::size_t window = std::size_t(rate) / 2;
    std::size_t lag = 0;
    double best = -1;
    for (std::size_t l = 0; l < std::size_t(rate) / 4 && l + window < out.size(); ++l) {
        const double c = correlation(out, track, l, window);
        if (c > best) best = c, lag = l;
    }
    ASSERT_GT(best, 0.95);
    const std::size_t second = lag + track.size();
    ASSERT_LT(second + window, out.size());
    const double again = correlation(out, track, second, window);
    std::printf("  the second pass repeats the track from its first sample: correlation %.4f\n", again);
    EXPECT_GT(again, 0.95) << "the loop's second pass does not repeat the track from its first sample";
}
