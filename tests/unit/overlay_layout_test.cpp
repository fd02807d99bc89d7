// The overlay's geometry without GL: nothing when hidden, everything on
// screen, the help lists every key, the meter follows the beat, bounded
// storage; and the demo's own keys and screenshot names.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/controls.h"
#include "render/overlay_layout.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

using namespace tribbles;

namespace {

OverlayView shown() {
    OverlayView o;
    o.visible = true;
    o.frame_ms = 16.66f;
    o.fps = 60;
    o.camera_mode = "follow";
    o.follow_target = 7;
    o.tribbles = 24;
    o.help_lines = kKeyHelp;
    o.help_count = kKeyHelpCount;
    return o;
}

} // namespace

TEST(OverlayLayout, HiddenDrawsNothing) {
    OverlayView o = shown();
    o.visible = false;
    std::vector<OverlayVertex> v;
    EXPECT_EQ(build_overlay(o, 0.5f, 1280, 720, 8192, &v), 0);
    EXPECT_TRUE(v.empty());
    EXPECT_EQ(build_overlay(shown(), 0.5f, 0, 0, 8192, &v), 0); // minimised
}

TEST(OverlayLayout, EverythingLandsOnScreenOnWholePixels) {
    for (auto [w, h] : {std::pair{1280, 720}, {640, 360}, {1920, 1080}}) {
        OverlayView o = shown();
        o.help = true;
        std::vector<OverlayVertex> v;
        v.reserve(8192 * 4);
        const int quads = build_overlay(o, 0.7f, w, h, 8192, &v);
        ASSERT_GT(quads, 100);
        ASSERT_EQ(v.size(), std::size_t(quads) * 4);
        for (const OverlayVertex& p : v) {
            ASSERT_GE(p.x, 0.0f);
            ASSERT_LE(p.x, float(w));
            ASSERT_GE(p.y, 0.0f);
            ASSERT_LE(p.y, float(h));
            ASSERT_EQ(p.y, std::floor(p.y)) << "blurry glyph row at " << w << "x" << h;
        }
    }
}

TEST(OverlayLayout, HelpAddsAPanelAndTheMeterFollowsTheBeat) {
    std::vector<OverlayVertex> v;
    OverlayView o = shown();
    const int status_only = build_overlay(o, 0.0f, 1280, 720, 8192, &v);
    o.help = true;
    EXPECT_GT(build_overlay(o, 0.0f, 1280, 720, 8192, &v), status_only + 500);
    o.help = false;
    // Beat 0 draws no fill; the fill (the meter's orange quad) grows in
    // proportion to the beat, and beats outside 0..1 are clamped.
    auto fill_width = [&](float beat) {
        build_overlay(o, beat, 1280, 720, 8192, &v);
        float x0 = INFINITY, x1 = -INFINITY;
        for (const OverlayVertex& p : v)
            if (p.rgba[0] == 255 && p.rgba[1] == 160 && p.rgba[2] == 60) {
                x0 = std::min(x0, p.x);
                x1 = std::max(x1, p.x);
            }
        return x1 >= x0 ? x1 - x0 : 0.0f;
    };
    EXPECT_EQ(build_overlay(o, 0.0f, 1280, 720, 8192, &v) + 1, build_overlay(o, 0.5f, 1280, 720, 8192, &v));
    EXPECT_EQ(fill_width(0.0f), 0.0f);
    EXPECT_EQ(fill_width(NAN), 0.0f);
    const float full = fill_width(1.0f);
    EXPECT_GT(full, 50.0f); // 80 font pixels at 720p's scale 2
    EXPECT_LT(fill_width(0.25f), fill_width(0.5f));
    EXPECT_LT(fill_width(0.5f), full);
    EXPECT_NEAR(fill_width(0.5f), 0.5f * full, 2.0f);
    EXPECT_NEAR(fill_width(0.25f), 0.25f * full, 2.0f);
    EXPECT_EQ(fill_width(7.0f), full);
}

TEST(OverlayLayout, NoGlyphNeedsMoreThanElevenQuads) {
    // overlay_layout.cpp sizes each string's room by this bound.
    static char buffer[64 * 64];
    int most = 0;
    for (char c = 32; c < 127; ++c) {
        char s[2] = {c, 0};
        most = std::max(most, stb_easy_font_print(0, 0, s, nullptr, buffer, sizeof buffer));
    }
    EXPECT_LE(most, 11);
}

TEST(OverlayLayout, StaysWithinItsBudgetAndStorage) {
    OverlayView o = shown();
    o.help = true;
    std::vector<OverlayVertex> v;
    v.reserve(200 * 4);
    const auto* storage = v.data();
    EXPECT_EQ(build_overlay(o, 1.0f, 1280, 720, 200, &v), 200);
    EXPECT_EQ(v.data(), storage); // no reallocation: nothing allocated per frame
}

TEST(OverlayLayout, StatusNamesTimeModeTargetCountAndMouse) {
    char buf[256];
    OverlayView o = shown();
    format_status(o, buf, sizeof buf);
    const std::string s = buf;
    EXPECT_NE(s.find("16.7 ms"), std::string::npos) << s;
    EXPECT_NE(s.find("60 fps"), std::string::npos) << s;
    EXPECT_NE(s.find("camera: follow (tribble 7)"), std::string::npos) << s;
    EXPECT_NE(s.find("tribbles: 24"), std::string::npos) << s;
    o.mouse_captured = false;
    o.follow_target = -1;
    o.frame_ms = NAN;
    format_status(o, buf, sizeof buf);
    EXPECT_NE(std::string(buf).find("Tab or click"), std::string::npos);
    EXPECT_EQ(std::string(buf).find("tribble 7"), std::string::npos);
    EXPECT_EQ(std::string(buf).find("nan"), std::string::npos);
}

TEST(OverlayLayout, StatusShowsAutosPresetAndScaleOnlyWhenAutoIsOn) {
    char buf[256];
    OverlayView o = shown();
    o.preset = "medium";
    o.render_scale = 1.0f;
    format_status(o, buf, sizeof buf);
    EXPECT_EQ(std::string(buf).find("medium"), std::string::npos) << buf; // the headless overlay is unchanged
    o.auto_quality = true;
    o.render_scale = 0.7f;
    format_status(o, buf, sizeof buf);
    EXPECT_NE(std::string(buf).find("auto: medium at 70%"), std::string::npos) << buf;
    o.auto_quality = false; // a pinned render scale below 1 is said too
    format_status(o, buf, sizeof buf);
    EXPECT_NE(std::string(buf).find("quality: medium at 70%"), std::string::npos) << buf;
}

TEST(OverlayLayout, ScaleFollowsTheScreenHeight) {
    EXPECT_EQ(overlay_scale(180), 1);
    EXPECT_EQ(overlay_scale(360), 1);
    EXPECT_EQ(overlay_scale(720), 2);
    EXPECT_EQ(overlay_scale(1080), 3);
    EXPECT_EQ(overlay_scale(100000), 8);
}

TEST(FrameRateMeter, AveragesOverItsWindow) {
    FrameRateMeter m;
    for (int i = 0; i < 20; ++i) m.add(0.010, 0.020); // 10 ms of work, 50 frames a second
    EXPECT_NEAR(m.ms, 10.0f, 1e-3f);
    EXPECT_NEAR(m.fps, 50.0f, 1e-3f);
    m.add(NAN, 0.02);
    m.add(-1, 0.02);
    EXPECT_NEAR(m.ms, 10.0f, 1e-3f);
}

TEST(Controls, HelpListsEveryKey) {
    // Every key the demo reads, as written in the help panel's first column.
    const char* keys[] = {"W", "A", "S", "D", "Q", "E", "mouse", "Shift", "M", "N", "F", "Tab", "H", "F1", "F2", "O",
                          "F12", "Esc"};
    for (const char* key : keys) {
        bool found = false;
        for (int i = 0; i < kKeyHelpCount; ++i) {
            char words[64];
            std::snprintf(words, sizeof words, "%s", kKeyHelp[i].keys);
            for (char* w = std::strtok(words, " /"); w; w = std::strtok(nullptr, " /")) found |= std::strcmp(w, key) == 0;
        }
        EXPECT_TRUE(found) << key << " is missing from the help";
    }
}

TEST(Controls, KeysMapToActions) {
    InputFrame in;
    for (Key k : {Key::F, Key::F1, Key::O, Key::Tab, Key::F12}) in.pressed.push_back(k);
    AppActions a = app_actions_from_input(in);
    EXPECT_TRUE(a.toggle_fullscreen && a.toggle_help && a.toggle_overlay && a.toggle_mouse && a.screenshot);
    EXPECT_FALSE(a.quit);
    in.pressed = {Key::H};
    EXPECT_TRUE(app_actions_from_input(in).toggle_help);
    EXPECT_FALSE(app_actions_from_input(in).toggle_panel);
    in.pressed = {Key::F2};
    EXPECT_TRUE(app_actions_from_input(in).toggle_panel);
    in.pressed = {Key::Escape};
    EXPECT_TRUE(app_actions_from_input(in).quit);
    in.pressed.clear();
    in.close_requested = true;
    EXPECT_TRUE(app_actions_from_input(in).quit);
}

TEST(Controls, ScreenshotNamesAreDatedAndNeverOverwrite) {
    char dir[] = "/tmp/tribbles_shots_XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    const std::time_t when = 1700000000;
    std::tm local{};
    localtime_r(&when, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    const std::string first = unused_screenshot_path(dir, when);
    EXPECT_EQ(first, std::string(dir) + "/tribbles-" + stamp + ".png");
    std::fclose(std::fopen(first.c_str(), "w"));
    const std::string second = unused_screenshot_path(dir, when);
    EXPECT_EQ(second, std::string(dir) + "/tribbles-" + stamp + "-2.png");
    std::remove(first.c_str());
    ::rmdir(dir);
}
