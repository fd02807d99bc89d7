#include <gtest/gtest.h>

#include <stdexcept>

#include "demo/tunables.h"
#include "core/settings.h"

using namespace tribbles;

namespace {
Settings demo_settings() {
    Settings s;
    register_tunables(s);
    return s;
}
} // namespace

TEST(Settings, EverySpecTunableExists) {
    const Settings s = demo_settings();
    for (const char* name : {"fur.shells", "fur.lod", "shadow.enabled", "shadow.size", "shadow.pcf", "cull.enabled",
                             "physics.hz"})
        EXPECT_TRUE(s.has(name)) << name;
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
    EXPECT_EQ(s.get_int("fur.shells"), 8);
    s.apply_quality(Quality::Reference);
    EXPECT_EQ(s.get_int("fur.shells"), 128);
    EXPECT_FALSE(s.get_bool("cull.enabled"));
}

TEST(Settings, ExplicitValuesWinOverPresets) {
    Settings s = demo_settings();
    std::string error;
    ASSERT_TRUE(s.set_assignment("fur.shells=12", &error)) << error;
    s.apply_quality(Quality::Reference);
    EXPECT_EQ(s.get_int("fur.shells"), 12);
    EXPECT_EQ(s.get_int("shadow.size"), 4096);
}

TEST(Settings, AcceptsBoolSpellings) {
    Settings s = demo_settings();
    std::string error;
    for (const char* v : {"0", "off", "false"}) {
        ASSERT_TRUE(s.set("fur.lod", v, &error));
        EXPECT_FALSE(s.get_bool("fur.lod"));
    }
    for (const char* v : {"1", "on", "true"}) {
        ASSERT_TRUE(s.set("fur.lod", v, &error));
        EXPECT_TRUE(s.get_bool("fur.lod"));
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
    const Settings s = demo_settings();
    EXPECT_THROW(s.get("fur.shell"), std::logic_error);
}

TEST(Settings, OverrideClampsToRange) {
    Settings s = demo_settings();
    s.override_value("fur.shells", 1e9);
    EXPECT_EQ(s.get_int("fur.shells"), 128);
    s.override_value("fur.shells", 3.6);
    EXPECT_EQ(s.get_int("fur.shells"), 4);
}

TEST(Settings, QuotedValuesStayOnOneLine) {
    Settings s = demo_settings();
    std::string error;
    EXPECT_FALSE(s.set_assignment("fur.shells=\x01\n", &error));
    EXPECT_NE(error.find("'\\x01\\x0a'"), std::string::npos) << error;
    EXPECT_FALSE(s.set_assignment("no\nsuch=1", &error));
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}
