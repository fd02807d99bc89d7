// The pure parts of recording: which container a --record path asks for,
// the progress line, and the music handed to the audio encoder (exact
// lengths, skipping, looping or silence at the track's end).
#include <gtest/gtest.h>

#include <cmath>

#include "record/audio_track_source.h"
#include "record/record_progress.h"
#include "record/record_target.h"

using namespace tribbles::record;

namespace {

const std::string kTrack = std::string(TRIBBLES_TEST_ASSETS) + "/music/tribble_groove.ogg";

RecordTarget::Kind kind(const std::string& path, bool folder = false) {
    return classify_record_target(path, folder).kind;
}

double energy(const float* samples, int n) {
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += double(samples[i]) * samples[i];
    return sum;
}

} // namespace

TEST(RecordTarget, ExtensionsNameTheContainer) {
    EXPECT_EQ(classify_record_target("out.mp4", false).container, Container::Mp4);
    EXPECT_EQ(classify_record_target("d/OUT.MKV", false).container, Container::Mkv);
    EXPECT_EQ(classify_record_target("/tmp/a.b/clip.webm", false).container, Container::Webm);
    EXPECT_EQ(kind("out.webm"), RecordTarget::Kind::Video);
    EXPECT_STREQ(container_spec(Container::Webm).video_codec, "libvpx-vp9");
    EXPECT_STREQ(container_spec(Container::Mp4).audio_codec, "aac");
}

TEST(RecordTarget, FoldersKeepThePngFrames) {
    EXPECT_EQ(kind("frames"), RecordTarget::Kind::PngFolder);
    EXPECT_EQ(kind("runs.v2/frames"), RecordTarget::Kind::PngFolder); // a dot in a parent folder
    EXPECT_EQ(kind(".hidden"), RecordTarget::Kind::PngFolder);
    EXPECT_EQ(kind("frames/"), RecordTarget::Kind::PngFolder);
    EXPECT_EQ(kind("old.mp4", /*folder=*/true), RecordTarget::Kind::PngFolder); // an existing folder wins
}

TEST(RecordTarget, UnknownExtensionsAreRefused) {
    const RecordTarget t = classify_record_target("clip.avi", false);
    EXPECT_EQ(t.kind, RecordTarget::Kind::Unknown);
    EXPECT_EQ(t.extension, ".avi");
    EXPECT_NE(unknown_container_message(t).find("'.avi'"), std::string::npos);
    EXPECT_EQ(kind("clip.mp4.bak"), RecordTarget::Kind::Unknown);
}

TEST(RecordProgress, SaysFramesRateAndTimeLeft) {
    EXPECT_EQ(RecordProgress::line("out.mp4", 40, 120, 5.0), "recording out.mp4: frame 40/120, 8.0 fps, 0:10 left");
    EXPECT_EQ(RecordProgress::line("out.mp4", 10, 1000, 1.0), "recording out.mp4: frame 10/1000, 10.0 fps, 1:39 left");
    EXPECT_EQ(RecordProgress::line("d", 7, std::nullopt, 2.0), "recording d: frame 7, 3.5 fps");
}

TEST(AudioTrackSource, HandsOutExactlyWhatIsAsked) {
    // Reads of any size, across the decoder's blocks, join up to one long read.
    AudioTrackSource pieces, whole;
    std::string error;
    ASSERT_TRUE(pieces.open({kTrack, 0.0, true}, &error)) << error;
    ASSERT_TRUE(whole.open({kTrack, 0.0, true}, &error)) << error;
    EXPECT_EQ(pieces.channels(), 2);
    EXPECT_EQ(pieces.sample_rate(), 44100);
    ASSERT_TRUE(whole.read(88200, &error));
    int at = 0;
    for (int n : {1, 1000, 4096, 7, 44100, 38996}) {
        ASSERT_TRUE(pieces.read(n, &error)) << error;
        for (int c = 0; c < 2; ++c)
            for (int i = 0; i < n; ++i) ASSERT_EQ(pieces.planes()[c][i], whole.planes()[c][at + i]) << at + i;
        at += n;
    }
    EXPECT_EQ(at, 88200);
    EXPECT_GT(energy(whole.planes()[0], 88200), 0.0); // two seconds of music, not silence
}

TEST(AudioTrackSource, StartsWhereAsked) {
    // Reading 1.5 s and then 0.25 s gives what a source opened at 1.5 s gives.
    AudioTrackSource from_zero, from_start;
    std::string error;
    ASSERT_TRUE(from_zero.open({kTrack, 0.0, true}, &error)) << error;
    ASSERT_TRUE(from_start.open({kTrack, 1.5, true}, &error)) << error;
    ASSERT_TRUE(from_zero.read(66150, &error));
    ASSERT_TRUE(from_zero.read(11025, &error));
    ASSERT_TRUE(from_start.read(11025, &error));
    for (int i = 0; i < 11025; i += 97) ASSERT_FLOAT_EQ(from_zero.planes()[1][i], from_start.planes()[1][i]) << i;
}

TEST(AudioTrackSource, EndsInSilenceOrLoops) {
    tribbles::audio::VorbisReader reader;
    std::string error;
    ASSERT_TRUE(reader.open(kTrack, &error)) << error;
    const std::int64_t length = reader.info().last_granule; // sample frames in the track
    ASSERT_GT(length, 44100);
    // One second from half a second before the end: the second half is
    // silent once, and the track's start again when looping.
    const double start = double(length - 22050) / 44100.0;
    AudioTrackSource once, looping, fresh;
    ASSERT_TRUE(once.open({kTrack, start, false}, &error)) << error;
    ASSERT_TRUE(looping.open({kTrack, start, true}, &error)) << error;
    ASSERT_TRUE(fresh.open({kTrack, 0.0, true}, &error)) << error;
    ASSERT_TRUE(once.read(44100, &error));
    ASSERT_TRUE(looping.read(44100, &error));
    ASSERT_TRUE(fresh.read(22050, &error));
    EXPECT_GT(energy(once.planes()[0], 22050), 0.0);
    EXPECT_EQ(energy(once.planes()[0] + 22050, 22050), 0.0);
    for (int i = 0; i < 22050; i += 89) ASSERT_FLOAT_EQ(looping.planes()[0][22050 + i], fresh.planes()[0][i]) << i;
}
