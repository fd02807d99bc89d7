// The benchmark's rows are what they say: the reference first and the most
// accurate setting of every knob, the naive baseline the 2007 way at high's
// image settings, every tunable a row names exists, names unique.
#include <set>

#include <gtest/gtest.h>

#include "bench/bench_rows.h"

namespace tribbles {
namespace {

Settings settings_of(const std::string& name) {
    for (const BenchRowSpec& row : bench_row_specs())
        if (row.name == name) {
            Settings s;
            std::string error;
            EXPECT_TRUE(row_settings(row, {}, &s, &error)) << error;
            return s;
        }
    ADD_FAILURE() << "no row " << name;
    return Settings();
}

TEST(BenchRows, ReferenceComesFirstAtTheMostAccurateSettings) {
    const std::vector<BenchRowSpec> rows = bench_row_specs();
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0].name, "reference");
    const Settings s = settings_of("reference");
    EXPECT_EQ(s.get_int("fur.shells"), 128);
    EXPECT_FALSE(s.get_bool("fur.lod"));
    EXPECT_FALSE(s.get_bool("cull.enabled"));
    EXPECT_EQ(s.get_int("fur.shadow_shells"), 128);
    EXPECT_EQ(s.get_int("shadow.size"), 4096);
    EXPECT_EQ(s.get_int("shadow.pcf"), 7); // the widest filter the tunable allows
}

TEST(BenchRows, NaiveDrawsTheOldWayAtHighsImageSettings) {
    const Settings naive = settings_of("naive"), high = settings_of("high");
    EXPECT_FALSE(naive.get_bool("fur.instanced"));
    EXPECT_FALSE(naive.get_bool("fur.lod"));
    EXPECT_FALSE(naive.get_bool("cull.enabled"));
    // The 2007 shadow pass drew 32 shells (high's main pass now draws up to 64
    // on near tribbles), against high's 3.
    EXPECT_EQ(naive.get_int("fur.shadow_shells"), 32);
    EXPECT_GT(naive.get_int("fur.shadow_shells"), high.get_int("fur.shadow_shells"));
    for (const char* same : {"fur.shells", "shadow.size", "shadow.pcf"})
        EXPECT_EQ(naive.get(same), high.get(same)) << same;
}

TEST(BenchRows, EveryRowIsValidAndNamedOnce) {
    std::set<std::string> names;
    for (const BenchRowSpec& row : bench_row_specs()) {
        EXPECT_TRUE(names.insert(row.name).second) << "twice: " << row.name;
        Settings s;
        std::string error;
        EXPECT_NO_THROW(EXPECT_TRUE(row_settings(row, {}, &s, &error)) << error) << row.name;
        for (const auto& [name, value] : row.set) EXPECT_EQ(s.get(name), value) << row.name << ": " << name;
    }
    for (const char* needed : {"low", "medium", "high", "naive"}) EXPECT_EQ(names.count(needed), 1u) << needed;
}

TEST(BenchRows, UserAssignmentsReachEveryRowButTheRowsOwnKnobWins) {
    const BenchRowSpec shells4 = bench_row_specs()[5];
    Settings s;
    std::string error;
    ASSERT_TRUE(row_settings(shells4, {"fur.tremble=0.3", "fur.shells=64"}, &s, &error)) << error;
    EXPECT_FLOAT_EQ(s.get_float("fur.tremble"), 0.3f);
    EXPECT_EQ(s.get_int("fur.shells"), 4) << shells4.name;
    Settings fresh;
    EXPECT_FALSE(row_settings(shells4, {"no.such=1"}, &fresh, &error));
}

} // namespace
} // namespace tribbles
