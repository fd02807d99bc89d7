// The benchmark's rows are what they say: the reference first and the most
// accurate setting of every knob, the naive baseline the 2007 way at high's
// image settings, every tunable a row names exists, names unique.
#include <set>

#include <gtest/gtest.h>

#include "bench/bench_rows.h"

namespace tribbles {
namespace {

Tunables tunables_of(const std::string& name) {
    for (const BenchRowSpec& row : bench_row_specs())
        if (row.name == name) {
            Tunables t;
            std::string error;
            EXPECT_TRUE(row_tunables(row, {}, &t, &error)) << error;
            return t;
        }
    ADD_FAILURE() << "no row " << name;
    return Tunables();
}

TEST(BenchRows, ReferenceComesFirstAtTheMostAccurateSettings) {
    const std::vector<BenchRowSpec> rows = bench_row_specs();
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows[0].name, "reference");
    const Tunables t = tunables_of("reference");
    EXPECT_EQ(t.fur.shells, 128);
    EXPECT_FALSE(t.fur.lod);
    EXPECT_FALSE(t.render.cull);
    EXPECT_EQ(t.fur.shadow_shells, 128);
    EXPECT_EQ(t.fur.shadow_solid, 0.0f); // every shadow shell whole, with its hair test
    EXPECT_EQ(t.shadow.size, 4096);
    EXPECT_EQ(t.shadow.pcf, 7); // the widest filter the tunable allows
    EXPECT_GE(t.fur.self_shadow, 32); // marched through the hairs, many steps
    EXPECT_EQ(t.fur.scale, 1.0f); // the shells at the frame's full resolution
    EXPECT_EQ(t.fur.shadow_pcf, 0); // the fur's shadow filtered as the room's
}

TEST(BenchRows, NaiveDrawsTheOldWayAtHighsImageSettings) {
    const Tunables naive = tunables_of("naive"), high = tunables_of("high");
    EXPECT_FALSE(naive.fur.instanced);
    EXPECT_FALSE(naive.fur.lod);
    EXPECT_FALSE(naive.render.cull);
    EXPECT_EQ(naive.fur.shadow_shells, high.fur.shells);
    EXPECT_EQ(naive.fur.shadow_solid, 0.0f); // shadow shells drawn whole, as 2007 did
    EXPECT_EQ(naive.fur.shells, high.fur.shells);
    EXPECT_EQ(naive.shadow.size, high.shadow.size);
    EXPECT_EQ(naive.shadow.pcf, high.shadow.pcf);
}

TEST(BenchRows, EveryRowIsValidAndNamedOnce) {
    std::set<std::string> names;
    for (const BenchRowSpec& row : bench_row_specs()) {
        EXPECT_TRUE(names.insert(row.name).second) << "twice: " << row.name;
        Tunables t;
        std::string error;
        EXPECT_TRUE(row_tunables(row, {}, &t, &error)) << error;
        // Every value a row sets is one its tunable allows.
        Settings check;
        for (const Settings::Entry& e : check.entries()) {
            EXPECT_GE(e.read(t), e.desc.min) << row.name << ": " << e.desc.name;
            EXPECT_LE(e.read(t), e.desc.max) << row.name << ": " << e.desc.name;
        }
    }
    for (const char* needed : {"low", "medium", "high", "naive"}) EXPECT_EQ(names.count(needed), 1u) << needed;
}

TEST(BenchRows, UserAssignmentsReachEveryRowButTheRowsOwnKnobWins) {
    const BenchRowSpec shells4 = bench_row_specs()[5];
    Tunables t;
    std::string error;
    ASSERT_TRUE(row_tunables(shells4, {"fur.tremble=0.3", "fur.shells=64"}, &t, &error)) << error;
    EXPECT_FLOAT_EQ(t.fur.tremble, 0.3f);
    EXPECT_EQ(t.fur.shells, 4) << shells4.name;
    Tunables fresh;
    EXPECT_FALSE(row_tunables(shells4, {"no.such=1"}, &fresh, &error));
}

} // namespace
} // namespace tribbles
