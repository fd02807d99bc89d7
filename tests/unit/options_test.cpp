#include <gtest/gtest.h>

#include <initializer_list>
#include <vector>

#include "demo/options.h"

using namespace tribbles;

namespace {

bool parse(std::initializer_list<const char*> args, Options* o, std::string* error) {
    std::vector<const char*> argv = {"tribbles"};
    argv.insert(argv.end(), args.begin(), args.end());
    return parse_options(int(argv.size()), argv.data(), o, error);
}

void expect_rejected(std::initializer_list<const char*> args, const char* fragment) {
    Options o;
    std::string error;
    EXPECT_FALSE(parse(args, &o, &error)) << *args.begin();
    EXPECT_NE(error.find(fragment), std::string::npos) << "message was: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line only: " << error;
}

} // namespace

TEST(Options, DefaultsMatchSpec) {
    Options o;
    std::string error;
    ASSERT_TRUE(parse({}, &o, &error));
    EXPECT_FALSE(o.headless);
    EXPECT_FALSE(o.frames.has_value());
    EXPECT_EQ(o.fps, 60.0);
    EXPECT_EQ(o.width, 1280);
    EXPECT_EQ(o.height, 720);
    EXPECT_EQ(o.seed, 1u);
    EXPECT_EQ(o.quality, Quality::High);
    EXPECT_EQ(o.camera, CameraMode::Free);
}

TEST(Options, ParsesEveryFlag) {
    Options o;
    std::string error;
    ASSERT_TRUE(parse({"--headless", "--frames", "30", "--fps", "24.5", "--size", "320x180", "--seed",
                       "18446744073709551615", "--tribbles", "200", "--quality", "low", "--set", "fur.shells=8",
                       "--set=shadow.pcf=5", "--no-music", "--camera", "follow", "--fullscreen", "--screenshot",
                       "a.png", "--record", "rec", "--stats", "s.json", "--list-settings"},
                      &o, &error))
        << error;
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(*o.frames, 30u);
    EXPECT_DOUBLE_EQ(o.fps, 24.5);
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 180);
    EXPECT_EQ(o.seed, 18446744073709551615ull);
    EXPECT_EQ(o.tribbles, 200);
    EXPECT_EQ(o.quality, Quality::Low);
    ASSERT_EQ(o.assignments.size(), 2u);
    EXPECT_EQ(o.assignments[1], "shadow.pcf=5");
    EXPECT_TRUE(o.no_music);
    EXPECT_EQ(o.camera, CameraMode::Follow);
    EXPECT_TRUE(o.fullscreen);
    EXPECT_EQ(o.screenshot, "a.png");
    EXPECT_EQ(o.record_path, "rec");
    EXPECT_EQ(o.stats_path, "s.json");
    EXPECT_TRUE(o.list_settings);
}

TEST(Options, BenchTakesOut) {
    Options o;
    std::string error;
    ASSERT_TRUE(parse({"--bench", "--out", "d"}, &o, &error));
    EXPECT_TRUE(o.bench);
    EXPECT_EQ(o.bench_out, "d");
    expect_rejected({"--out", "d"}, "--out only applies to --bench");
}

TEST(Options, RejectsUnknownFlags) {
    expect_rejected({"--no-such-flag"}, "unknown option '--no-such-flag'");
    expect_rejected({"headless"}, "unknown option");
}

TEST(Options, HeadlessNamesItsContext) {
    Options o;
    std::string error;
    ASSERT_TRUE(parse({"--headless"}, &o, &error)) << error;
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(o.headless_api, HeadlessApi::OsMesa); // the default, what goldens use
    for (auto [arg, api] : {std::pair{"--headless=egl", HeadlessApi::Egl}, {"--headless=osmesa", HeadlessApi::OsMesa}}) {
        Options p;
        ASSERT_TRUE(parse({arg}, &p, &error)) << error;
        EXPECT_TRUE(p.headless) << arg;
        EXPECT_EQ(p.headless_api, api) << arg;
    }
    expect_rejected({"--headless=1"}, "--headless: '1' is not osmesa or egl");
    expect_rejected({"--headless=EGL"}, "is not osmesa or egl");
    expect_rejected({"--headless="}, "is not osmesa or egl");
    expect_rejected({"--headless", "egl"}, "unknown option 'egl'"); // the API is joined by '='
}

TEST(Options, RejectsMissingValues) { expect_rejected({"--frames"}, "--frames needs a value"); }

TEST(Options, RejectsBadSizes) {
    for (const char* s : {"0x0", "-5x3", "99999x99999", "320", "x180", "320x", "320x180x2", "abc", "8193x10", "10x8193",
                          " 320x180", "320 x180", "+320x180"})
        expect_rejected({"--size", s}, "--size");
}

TEST(Options, AcceptsSizeLimits) {
    Options o;
    std::string error;
    ASSERT_TRUE(parse({"--size", "1x1"}, &o, &error));
    ASSERT_TRUE(parse({"--size", "8192x8192"}, &o, &error));
}

TEST(Options, RejectsBadFrames) {
    for (const char* f : {"abc", "-1", "0", "1.5", "1e3", "1000000001", "99999999999999999999999"})
        expect_rejected({"--frames", f}, "--frames");
}

TEST(Options, RejectsBadFps) {
    for (const char* f : {"0", "nan", "inf", "-inf", "-30", "1001", "abc", "60fps", "0.5", ""})
        expect_rejected({"--fps", f}, "--fps");
}

TEST(Options, RejectsBadSeeds) {
    expect_rejected({"--seed", "18446744073709551616"}, "--seed"); // 2^64
    expect_rejected({"--seed", "-1"}, "--seed");
    expect_rejected({"--seed", "0x10"}, "--seed");
}

TEST(Options, RejectsBadTribbleCounts) {
    expect_rejected({"--tribbles", "5001"}, "--tribbles");
    expect_rejected({"--tribbles", "-2"}, "--tribbles");
}

TEST(Options, RejectsBadEnums) {
    expect_rejected({"--quality", "ultra"}, "low, medium, high or reference");
    expect_rejected({"--camera", "orbit"}, "free, flight or follow");
}

TEST(Options, RejectsContradictions) { expect_rejected({"--music", "a.ogg", "--no-music"}, "contradict"); }

TEST(Options, UsageListsEverySpecOption) {
    const std::string usage = usage_text();
    for (const char* flag : {"--help", "--version", "--headless", "--frames", "--fps", "--size", "--seed", "--tribbles",
                             "--quality", "--set", "--list-settings", "--music", "--no-music", "--camera",
                             "--fullscreen", "--screenshot", "--record", "--stats", "--beats", "--bench", "--out"})
        EXPECT_NE(usage.find(flag), std::string::npos) << flag;
}

TEST(Options, MessagesStayOnOneLineWhateverTheInput) {
    // Found by tests/fuzz/fuzz_options: a newline inside an argument.
    expect_rejected({"--camera\n"}, "unknown option '--camera\\x0a'");
    expect_rejected({"--size", "3\n2"}, "'3\\x0a2'");
}

TEST(Options, QualityAutoIsTheWindowsDefaultAndAnyExplicitPresetPinsIt) {
    struct Case {
        std::initializer_list<const char*> args;
        bool auto_on;
    };
    for (const Case& c : {Case{{}, true}, Case{{"--headless"}, false}, Case{{"--headless", "--quality", "auto"}, true},
                          Case{{"--quality", "high"}, false}, Case{{"--quality", "low"}, false},
                          Case{{"--quality", "auto", "--quality", "medium"}, false}, Case{{"--quality=auto"}, true},
                          Case{{"--bench"}, false}}) {
        Options o;
        std::string error;
        ASSERT_TRUE(parse(c.args, &o, &error)) << error;
        EXPECT_EQ(auto_quality_on(o), c.auto_on) << (c.args.size() ? *c.args.begin() : "(none)") << " " << c.args.size();
    }
    Options o;
    std::string error;
    ASSERT_TRUE(parse({"--quality", "auto"}, &o, &error));
    EXPECT_EQ(o.quality, Quality::High); // where auto starts
    expect_rejected({"--quality", "Auto"}, "auto, low, medium, high or reference");
}
