#include <gtest/gtest.h>

#include <stdexcept>

#include "demo/tunables.h"

using namespace tribbles;

namespace {
Settings demo_settings() { return Settings(); }
} // namespace

TEST(Settings, EverySpecTunableExists) {
    const Settings s = demo_settings();
    for (const char* name : {"fur.shells", "fur.lod", "shadow.enabled", "shadow.size", "shadow.pcf", "cull.enabled",
                             "physics.hz"})
        EXPECT_NE(s.find(name), nullptr) << name;
}

TEST(Settings, EveryTunableIsDescribedAndItsPresetsAreInRange) {
    const Settings s = demo_settings();
    const std::string listing = s.describe();
    for (const Settings::Entry& e : s.entries()) {
        EXPECT_NE(listing.find(e.desc.name), std::string::npos);
        EXPECT_GT(std::string(e.desc.help).size(), 10u) << e.desc.name;
        EXPECT_LE(e.desc.min, e.desc.max);
        for (double v : e.desc.by_quality) {
            EXPECT_GE(v, e.desc.min) << e.desc.name;
            EXPECT_LE(v, e.desc.max) << e.desc.name;
        }
    }
}

TEST(Settings, QualityPresetsApply) {
    Settings s = demo_settings();
    s.apply_quality(Quality::Low);
    EXPECT_EQ(s.values().fur.shells, 12);
    s.apply_quality(Quality::Reference);
    EXPECT_EQ(s.values().fur.shells, 128);
    EXPECT_FALSE(s.values().render.cull);
}

TEST(Settings, ExplicitValuesWinOverPresets) {
    Settings s = demo_settings();
    std::string error;
    ASSERT_TRUE(s.set_assignment("fur.shells=12", &error)) << error;
    s.apply_quality(Quality::Reference);
    EXPECT_EQ(s.values().fur.shells, 12);
    EXPECT_EQ(s.values().shadow.size, 4096);
}

TEST(Settings, AcceptsBoolSpellings) {
    Settings s = demo_settings();
    std::string error;
    for (const char* v : {"0", "off", "false"}) {
        ASSERT_TRUE(s.set("fur.lod", v, &error));
        EXPECT_FALSE(s.values().fur.lod);
    }
    for (const char* v : {"1", "on", "true"}) {
        ASSERT_TRUE(s.set("fur.lod", v, &error));
        EXPECT_TRUE(s.values().fur.lod);
    }
}

TEST(Settings, RejectsBadValuesWithOneLine) {
    Settings s = demo_settings();
    struct Case {
        const char* assignment;
        const char* fragment;
    };
    for (const Case& c : {Case{"nope=1", "unknown setting 'nope'"}, Case{"fur.shells=-3", "out of range"},
                          Case{"fur.shells=1e9", "out of range"}, Case{"fur.shells=abc", "is not an integer"},
                          Case{"fur.shells=2.5", "is not an integer"}, Case{"fur.shells=", "is not an integer"},
                          Case{"fur.lod=2", "is not 0 or 1"}, Case{"physics.hz=nan", "is not an integer"},
                          Case{"physics.hz=inf", "is not an integer"}, Case{"fur.shells", "expects NAME=VALUE"},
                          Case{"=3", "expects NAME=VALUE"}}) {
        std::string error;
        EXPECT_FALSE(s.set_assignment(c.assignment, &error)) << c.assignment;
        EXPECT_NE(error.find(c.fragment), std::string::npos) << c.assignment << ": " << error;
        EXPECT_EQ(error.find('\n'), std::string::npos);
    }
}

TEST(Settings, UnknownNameInCodeIsAProgrammingError) {
    Settings s = demo_settings();
    EXPECT_EQ(s.find("fur.shell"), nullptr);
    EXPECT_THROW(s.override_value("fur.shell", 1), std::logic_error);
}

// The walkable view and the typed structs are one set of values: a write
// through either is seen by the other, for every knob.
TEST(Settings, TheWalkableViewReadsAndWritesTheTypedStructs) {
    Settings s = demo_settings();
    s.override_value("shadow.constant_bias", 7.5);
    EXPECT_EQ(s.values().shadow.constant_bias, 7.5f);
    s.values().fur.tremble = 0.25f;
    EXPECT_FLOAT_EQ(float(s.value(*s.find("fur.tremble"))), 0.25f);
    for (const Settings::Entry& e : s.entries()) {
        const double v = e.desc.kind == TunableKind::Bool ? 1 - s.value(e) : e.desc.max;
        s.override_value(e, v);
        EXPECT_EQ(s.value(e), v) << e.desc.name;
        EXPECT_EQ(e.read(s.values()), v) << e.desc.name;
    }
}

// A default-constructed struct is the high preset, so code that builds one
// without the registry runs what `--quality high` runs.
TEST(Settings, TheDefaultsAreTheHighPreset) {
    Settings s = demo_settings();
    s.apply_quality(Quality::Low);
    s.apply_quality(Quality::High);
    const Tunables defaults;
    for (const Settings::Entry& e : s.entries()) EXPECT_EQ(e.read(defaults), s.value(e)) << e.desc.name;
}

TEST(Settings, OverrideClampsToRange) {
    Settings s = demo_settings();
    s.override_value("fur.shells", 1e9);
    EXPECT_EQ(s.values().fur.shells, 128);
    s.override_value("fur.shells", 3.6);
    EXPECT_EQ(s.values().fur.shells, 4);
}

TEST(Settings, QuotedValuesStayOnOneLine) {
    Settings s = demo_settings();
    std::string error;
    EXPECT_FALSE(s.set_assignment("fur.shells=\x01\n", &error));
    EXPECT_NE(error.find("'\\x01\\x0a'"), std::string::npos) << error;
    EXPECT_FALSE(s.set_assignment("no\nsuch=1", &error));
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

// Code that needs a knob's entry names its member, not its string: a typo
// does not compile, and every member of the tables has exactly its entry.
TEST(Settings, EntryOfAMemberIsItsOwn) {
    Settings s = demo_settings();
    const Settings::Entry* scale = s.entry_of(&s.values().auto_quality.scale);
    ASSERT_NE(scale, nullptr);
    EXPECT_STREQ(scale->desc.name, "render.scale");
    EXPECT_STREQ(s.entry_of(&s.values().fur.shells)->desc.name, "fur.shells");
    EXPECT_STREQ(s.entry_of(&s.values().shadow.constant_bias)->desc.name, "shadow.constant_bias");
    const int elsewhere = 0;
    EXPECT_EQ(s.entry_of(&elsewhere), nullptr);
    const Settings copy = s; // entries are found by their place in the copy's own values
    EXPECT_EQ(copy.entry_of(&copy.values().fur.shells), &copy.entries()[std::size_t(s.find("fur.shells") - &s.entries()[0])]);
}
