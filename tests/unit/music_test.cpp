// The demo's Music without a device: bad tracks leave it silent with one
// line, the beat follows the demo clock reproducibly, the track can end the
// demo, and the beat cache gives back exactly what was analysed.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "audio/beat_cache.h"
#include "audio/music.h"
#include "audio/track_analysis.h"

using namespace tribbles;
using namespace tribbles::audio;

namespace {

const std::string kTrack = std::string(TRIBBLES_TEST_ASSETS) + "/music/tribble_groove.ogg";

MusicDesc headless(const std::string& path) {
    MusicDesc d;
    d.path = path;
    d.open_device = false;
    d.use_cache = false;
    return d;
}

std::vector<float> beats_over(Music& m, int frames, double fps) {
    std::vector<float> v;
    for (int i = 0; i < frames; ++i) {
        m.update(1.0 / fps);
        v.push_back(m.beat());
    }
    return v;
}

} // namespace

TEST(Music, ABadTrackIsOneLineAndSilence) {
    ::testing::internal::CaptureStderr();
    Music m;
    m.init(headless("/nonexistent/song.ogg"));
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(m.has_track());
    EXPECT_NE(err.find("without music"), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    for (float b : beats_over(m, 30, 60)) EXPECT_EQ(b, 0.0f);
    EXPECT_FALSE(m.finished());
    JsonWriter j;
    j.begin_object();
    m.write_stats(j);
    j.end_object();
    EXPECT_NE(j.str().find("\"track\": null"), std::string::npos) << j.str();
}

TEST(Music, BeatFollowsTheDemoClockReproducibly) {
    Music a, b;
    a.init(headless(kTrack));
    b.init(headless(kTrack));
    ASSERT_TRUE(a.has_track());
    const std::vector<float> va = beats_over(a, 600, 60), vb = beats_over(b, 600, 60);
    EXPECT_EQ(va, vb);
    float high = 0;
    int peaks = 0;
    for (std::size_t i = 0; i < va.size(); ++i) {
        EXPECT_GE(va[i], 0.0f);
        EXPECT_LE(va[i], 1.0f);
        high = std::max(high, va[i]);
        if (i > 0 && i + 1 < va.size() && va[i] > 0.3f && va[i] >= va[i - 1] && va[i] > va[i + 1]) ++peaks;
    }
    EXPECT_GT(high, 0.4f);
    // 10 s at 112 BPM: about 18 beats (the first 2 bars are a quiet intro).
    EXPECT_GE(peaks, 10);
    EXPECT_LE(peaks, 20);
    // The clock, not the frame rate, decides the value.
    Music c;
    c.init(headless(kTrack));
    const std::vector<float> vc = beats_over(c, 300, 30);
    EXPECT_FLOAT_EQ(vc[149], va[299]); // both at 5.0 s
}

TEST(Music, WithoutLoopTheTrackEndsTheDemo) {
    MusicDesc d = headless(kTrack);
    d.loop = false;
    Music m;
    m.init(d);
    ASSERT_TRUE(m.has_track());
    const double duration = m.track().duration_s;
    m.update(duration - 1.0);
    EXPECT_FALSE(m.finished());
    m.update(1.5);
    EXPECT_TRUE(m.finished());
    // Looping it never ends and wraps around.
    Music l;
    l.init(headless(kTrack));
    l.update(duration + 5.0);
    EXPECT_FALSE(l.finished());
    EXPECT_NEAR(l.track_seconds(), 5.0, 1e-6);
}

TEST(BeatCache, GivesBackExactlyWhatWasStored) {
    const std::string dir = std::string(TRIBBLES_TEST_OUT) + "/beat_cache";
    BeatTrack t;
    AnalysisReport report;
    std::string error;
    ASSERT_TRUE(analyze_file(kTrack, &t, &report, &error)) << error;
    ASSERT_TRUE(store_cached_beats(dir, 42, t));
    BeatTrack back;
    ASSERT_TRUE(load_cached_beats(dir, 42, &back));
    EXPECT_EQ(back.beats, t.beats);
    EXPECT_EQ(back.strength, t.strength);
    EXPECT_EQ(back.bpm, t.bpm);
    EXPECT_EQ(back.decay_s, t.decay_s);
    EXPECT_FALSE(load_cached_beats(dir, 43, &back)); // another track
    // A damaged cache file is ignored, not trusted.
    char name[64];
    std::snprintf(name, sizeof name, "/%016llx.beats", 42ull);
    std::FILE* f = std::fopen((dir + name).c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::fseek(f, 100, SEEK_SET);
    const double nan = std::nan("");
    std::fwrite(&nan, sizeof nan, 1, f);
    std::fclose(f);
    EXPECT_FALSE(load_cached_beats(dir, 42, &back));
    std::remove((dir + name).c_str());
    EXPECT_FALSE(load_cached_beats(dir, 42, &back));
}

// Found by tests/fuzz/fuzz_beat_cache: a header with a negative duration (or
// a non-finite backbeat) was accepted; the demo would end at once with
// music.loop=0 and write NaN into the stats.
TEST(BeatCache, RefusesAHeaderTheDemoCannotUse) {
    const std::string dir = std::string(TRIBBLES_TEST_OUT) + "/beat_cache_header";
    BeatTrack t;
    t.duration_s = 2.0;
    t.bpm = 120;
    t.beats = {0.5, 1.0, 1.5};
    t.strength = {0.5f, 1.0f, 0.25f};
    char name[64];
    std::snprintf(name, sizeof name, "/%016llx.beats", 7ull);
    const struct { long offset; double value; } damage[] = {{24, -0.05}, {40, std::nan("")}, {40, HUGE_VAL}};
    for (const auto& d : damage) {
        ASSERT_TRUE(store_cached_beats(dir, 7, t));
        BeatTrack back;
        ASSERT_TRUE(load_cached_beats(dir, 7, &back));
        std::FILE* f = std::fopen((dir + name).c_str(), "r+b");
        ASSERT_NE(f, nullptr);
        std::fseek(f, d.offset, SEEK_SET);
        std::fwrite(&d.value, sizeof d.value, 1, f);
        std::fclose(f);
        EXPECT_FALSE(load_cached_beats(dir, 7, &back)) << "offset " << d.offset << " value " << d.value;
    }
}
