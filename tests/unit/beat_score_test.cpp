// score_beats, the F-measure every beat figure of the project rests on, on
// hand-made cases whose answers are known: exact, shifted inside and outside
// the 70 ms tolerance, double and half tempo, a true beat matched only once,
// empty lists.
#include <gtest/gtest.h>

#include <vector>

#include "audio/analysis/beat_eval.h"

using namespace tribbles::audio;

namespace {

std::vector<double> grid(double first, double period, int n) {
    std::vector<double> t;
    for (int i = 0; i < n; ++i) t.push_back(first + period * i);
    return t;
}

std::vector<double> shifted(std::vector<double> t, double by) {
    for (double& x : t) x += by;
    return t;
}

} // namespace

TEST(BeatScore, ExactBeatsScoreOne) {
    const std::vector<double> truth = grid(0.5, 0.5, 40);
    const BeatScore s = score_beats(truth, truth);
    EXPECT_EQ(s.hits, 40);
    EXPECT_EQ(s.detected, 40);
    EXPECT_EQ(s.truth, 40);
    EXPECT_DOUBLE_EQ(s.precision, 1.0);
    EXPECT_DOUBLE_EQ(s.recall, 1.0);
    EXPECT_DOUBLE_EQ(s.f, 1.0);
}

TEST(BeatScore, ShiftInsideTheToleranceStillHits) {
    const std::vector<double> truth = grid(0.5, 0.5, 40);
    EXPECT_DOUBLE_EQ(score_beats(shifted(truth, 0.069), truth).f, 1.0);
    EXPECT_DOUBLE_EQ(score_beats(shifted(truth, -0.069), truth).f, 1.0);
}

TEST(BeatScore, ShiftOutsideTheToleranceMissesEverything) {
    const std::vector<double> truth = grid(0.5, 0.5, 40);
    for (double by : {0.071, -0.071, 0.25}) {
        const BeatScore s = score_beats(shifted(truth, by), truth);
        EXPECT_EQ(s.hits, 0) << by;
        EXPECT_DOUBLE_EQ(s.f, 0.0) << by;
    }
}

TEST(BeatScore, ToleranceIsAParameter) {
    const std::vector<double> truth = grid(0.5, 0.5, 10);
    EXPECT_DOUBLE_EQ(score_beats(shifted(truth, 0.1), truth, 0.11).f, 1.0);
    EXPECT_DOUBLE_EQ(score_beats(shifted(truth, 0.1), truth, 0.09).f, 0.0);
}

TEST(BeatScore, DoubleAndHalfTempo) {
    // Double: every true beat found and as many false ones between them.
    // Half: every other true beat found, nothing false.
    const std::vector<double> truth = grid(0.5, 0.5, 40);
    const struct { double period; int hits; double precision, recall; } cases[] = {{0.25, 40, 0.5, 1.0},
                                                                                 {1.0, 20, 1.0, 0.5}};
    for (const auto& c : cases) {
        const BeatScore s = score_beats(grid(0.5, c.period, int(20 / c.period)), truth);
        EXPECT_EQ(s.hits, c.hits) << c.period;
        EXPECT_DOUBLE_EQ(s.precision, c.precision) << c.period;
        EXPECT_DOUBLE_EQ(s.recall, c.recall) << c.period;
        EXPECT_NEAR(s.f, 2.0 / 3.0, 1e-12) << c.period;
    }
}

TEST(BeatScore, ATrueBeatIsMatchedOnlyOnce) {
    // Two detections 20 ms either side of one true beat: one hit, one false.
    const BeatScore s = score_beats({0.98, 1.02}, {1.0});
    EXPECT_EQ(s.hits, 1);
    EXPECT_DOUBLE_EQ(s.precision, 0.5);
    EXPECT_DOUBLE_EQ(s.recall, 1.0);
}

TEST(BeatScore, EarlyDetectionTakesTheEarlierBeat) {
    // 0.95 may only match 1.0; 1.04 then matches 1.1 (60 ms): both hit.
    const BeatScore s = score_beats({0.95, 1.04}, {1.0, 1.1});
    EXPECT_EQ(s.hits, 2);
    EXPECT_DOUBLE_EQ(s.f, 1.0);
}

TEST(BeatScore, EmptyLists) {
    const std::vector<double> truth = grid(0.5, 0.5, 10);
    const BeatScore none_found = score_beats({}, truth);
    EXPECT_EQ(none_found.hits, 0);
    EXPECT_DOUBLE_EQ(none_found.f, 0.0);
    EXPECT_DOUBLE_EQ(none_found.recall, 0.0);
    const BeatScore no_truth = score_beats(truth, {});
    EXPECT_DOUBLE_EQ(no_truth.f, 0.0);
    EXPECT_DOUBLE_EQ(no_truth.precision, 0.0);
    // Silence detected as silence is a perfect answer.
    EXPECT_DOUBLE_EQ(score_beats({}, {}).f, 1.0);
}
