// The MIR beat metrics (beat_eval.h) on beat lists whose scores are known by
// construction, the tempo-varying grid (tempo_path.h) following a tempo
// change that a single period cannot, and where the beats are placed (swing
// and the file's end included).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "audio/analysis/beat_eval.h"
#include "audio/analysis/beat_tracker.h"
#include "audio/analysis/tempo_path.h"

using namespace tribbles::audio;

namespace {

std::vector<double> grid(double start, double period, int count) {
    std::vector<double> v;
    for (int i = 0; i < count; ++i) v.push_back(start + i * period);
    return v;
}

// The beats track_beats places on `onsets` (no phase shift), as seconds.
std::vector<double> tracked_seconds(const std::vector<float>& onsets, double period, double rate) {
    std::vector<double> seconds;
    for (double f : track_beats(onsets, period, 0, rate)) seconds.push_back(f / rate);
    return seconds;
}

// A minute of silent onset frames at `rate`, and one onset of `value` at t seconds.
std::vector<float> silent_minute(double rate) { return std::vector<float>(std::size_t(61 * rate), 0.0f); }
void put(std::vector<float>& onsets, double t, double rate, float value) { onsets[std::size_t(std::lround(t * rate))] = value; }

// F of the beats track_beats places on `onsets` (120 BPM) against `beats`.
double tracked_f(const std::vector<float>& onsets, const std::vector<double>& beats, double rate) {
    return score_beats(tracked_seconds(onsets, 0.5 * rate, rate), beats).f;
}

// A minute at 120 BPM that from 40 s (beat 80) slows to 75 BPM, the
// interval growing 8% a beat, holds six beats there and comes back up to
// 120 (beats 80-97 are the slowed ones): beyond the grid's +-30% and faster
// than its 8 s windows.
std::vector<double> slowing_minute() {
    std::vector<double> beats = grid(0.5, 0.5, 80);
    double interval = 0.5;
    for (int k = 0; k < 6; ++k) beats.push_back(beats.back() + (interval *= 1.08));
    for (int k = 0; k < 6; ++k) beats.push_back(beats.back() + interval);
    for (int k = 0; k < 6; ++k) beats.push_back(beats.back() + (interval /= 1.08));
    while (beats.back() < 59.5) beats.push_back(beats.back() + 0.5);
    return beats;
}

std::vector<double> shifted(std::vector<double> t, double by) {
    for (double& x : t) x += by;
    return t;
}

} // namespace

TEST(BeatMetrics, ThePerfectTrackerScoresOneEverywhere) {
    const std::vector<double> truth = grid(0, 0.5, 120); // 120 BPM, 60 s
    const BeatEvaluation e = evaluate_beats(truth, truth, 120);
    EXPECT_DOUBLE_EQ(e.f, 1);
    EXPECT_DOUBLE_EQ(e.f_allowed, 1);
    EXPECT_DOUBLE_EQ(e.cmlt, 1);
    EXPECT_DOUBLE_EQ(e.amlt, 1);
    EXPECT_DOUBLE_EQ(e.p_score, 1);
    EXPECT_TRUE(e.tempo_annotated);
    EXPECT_NEAR(e.true_bpm, 120, 1e-9);
}

TEST(BeatMetrics, DoubleTempoCountsOnlyAtTheAllowedLevels) {
    const std::vector<double> truth = grid(0, 0.5, 120);
    const BeatEvaluation e = evaluate_beats(grid(0, 0.25, 240), truth, 240);
    EXPECT_NEAR(e.f, 2.0 / 3.0, 0.01); // every true beat hit, half the detections extra
    EXPECT_NEAR(e.f_allowed, 1, 0.01); // (one detection past the last true beat)
    EXPECT_LT(e.cmlt, 0.01);           // the intervals are half the true ones
    EXPECT_NEAR(e.amlt, 1, 0.01);
    EXPECT_FALSE(e.tempo_annotated);
    EXPECT_TRUE(e.tempo_allowed);
}

TEST(BeatMetrics, HalfTempoInEitherPhaseIsAllowed) {
    const std::vector<double> truth = grid(0, 0.5, 120);
    for (double start : {0.0, 0.5}) {
        const BeatEvaluation e = evaluate_beats(grid(start, 1.0, 60), truth, 60);
        EXPECT_NEAR(e.f, 2.0 / 3.0, 0.01) << start;
        EXPECT_DOUBLE_EQ(e.f_allowed, 1) << start;
        EXPECT_DOUBLE_EQ(e.amlt, 1) << start;
    }
}

TEST(BeatMetrics, TheOffBeatFailsFAndCmlButPassesAml) {
    const std::vector<double> truth = grid(0, 0.5, 120);
    const BeatEvaluation e = evaluate_beats(grid(0.25, 0.5, 120), truth, 120);
    EXPECT_DOUBLE_EQ(e.f, 0);
    EXPECT_NEAR(e.f_allowed, 2.0 / 3.0, 0.01); // off-beats are not an allowed level: they only match half of double tempo
    EXPECT_DOUBLE_EQ(e.cmlt, 0);
    EXPECT_NEAR(e.amlt, 1, 0.01);              // they are among AMLt's
    EXPECT_DOUBLE_EQ(e.p_score, 0);   // 25% of the interval away: outside P-score's 20%
    EXPECT_TRUE(e.tempo_annotated);
}

TEST(BeatMetrics, ContinuityCountsEveryCorrectBeat) {
    // A quarter of the beats a third of a beat late: those fail, the rest count.
    const std::vector<double> truth = grid(0, 0.5, 120);
    std::vector<double> detected = truth;
    for (std::size_t i = 60; i < 90; ++i) detected[i] += 0.5 / 3;
    const BeatEvaluation e = evaluate_beats(detected, truth, 120, 0);
    EXPECT_NEAR(e.cmlt, 0.75, 0.02); // the first shifted beat and the one after it have odd intervals
    EXPECT_NEAR(e.f, 0.75, 0.01);
}

TEST(BeatMetrics, FirstSecondsAreSkipped) {
    const std::vector<double> truth = grid(0, 0.5, 120);
    std::vector<double> detected = grid(0.25, 0.5, 10); // wrong during the first 5 s ...
    for (double t : grid(5, 0.5, 110)) detected.push_back(t); // ... right after
    EXPECT_DOUBLE_EQ(evaluate_beats(detected, truth, 120).f, 1);
    EXPECT_LT(evaluate_beats(detected, truth, 120, 0).f, 0.95);
}

TEST(TempoPath, FollowsATempoChange) {
    // Clicks at 120 BPM for 30 s, then 150 BPM for 30 s (25%: inside the grid's +-30%).
    const double rate = 86.13;
    std::vector<double> beats = grid(0.3, 0.5, 60);
    for (double t : grid(beats.back() + 60.0 / 150, 60.0 / 150, 74)) beats.push_back(t);
    std::vector<float> onsets(std::size_t(61 * rate), 0.0f);
    for (double t : beats) onsets[std::size_t(std::lround(t * rate))] = 4.0f;
    const std::vector<float> periods = local_periods(onsets, 0.5 * rate, rate);
    ASSERT_EQ(periods.size(), onsets.size());
    EXPECT_NEAR(periods[std::size_t(10 * rate)], 0.5 * rate, 0.02 * 0.5 * rate);
    EXPECT_NEAR(periods[std::size_t(50 * rate)], 60.0 / 150 * rate, 0.03 * 0.5 * rate); // the grid is 1.4% a step
    // The beats follow it: F over the whole minute, as frames turned into seconds.
    const std::vector<double> found = tracked_seconds(onsets, 0.5 * rate, rate);
    EXPECT_GE(score_beats(found, beats).f, 0.97);
}

TEST(TempoPath, BeatsFollowWhatIsOnEveryBeatNotAFewLoudHits) {
    // 120 BPM: an onset of 2 on every beat, and a loud hit of 10 half-way
    // after every fourth beat. Summed raw, the off-beat grid wins (10 / 4 >
    // 2); the tracker compresses the onsets first, so the beats stay on the
    // part that is there every time.
    const double rate = 86.13;
    const std::vector<double> beats = grid(0.3, 0.5, 120);
    std::vector<float> onsets = silent_minute(rate);
    for (std::size_t k = 0; k < beats.size(); ++k) {
        put(onsets, beats[k], rate, 2.0f);
        if (k % 4 == 0 && k + 1 < beats.size()) put(onsets, beats[k] + 0.25, rate, 10.0f);
    }
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.97);
}

TEST(TempoPath, BeatsGoWhereMostBeatsAreNotASixteenthOff) {
    // 120 BPM: an onset of 2 on every beat, one of 1.5 a sixteenth before
    // it, and there a loud hit of 20 before every third beat. The path sums
    // what it meets, compressed (3 x 1.4 on the beats < 4.5 + 2 x 1.2 a
    // sixteenth early) and sits a quarter beat early; most beats are
    // stronger on the beat, so the median moves it back (quarter_phase).
    const double rate = 86.13;
    const std::vector<double> beats = grid(0.5, 0.5, 118);
    std::vector<float> onsets = silent_minute(rate);
    for (std::size_t k = 0; k < beats.size(); ++k) {
        put(onsets, beats[k], rate, 2.0f);
        put(onsets, beats[k] - 0.125, rate, k % 3 == 0 ? 20.0f : 1.5f);
    }
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.97);
}

TEST(TempoPath, BeatsComeOffASwungOffBeat) {
    // 120 BPM with triplet swing: a bass note of 2.5 on every swung
    // off-beat (two thirds into the beat) throughout, alone for the first
    // 12 s, and from there a drum hit of 3 on every beat. The path starts
    // on the bass and holds it (F 0); on the beat the onsets are stronger,
    // but a quarter beat from the path is a twelfth of a beat (42 ms) short
    // of it. The quarter-beat moves are judged by the strongest onset in
    // each sixteenth's slot and go where it lies (quarter_phase): F 1.
    const double rate = 86.13;
    const std::vector<double> beats = grid(0.5, 0.5, 118);
    std::vector<float> onsets = silent_minute(rate);
    for (double t : beats) {
        put(onsets, t + 2.0 / 3.0 * 0.5, rate, 2.5f);
        if (t >= 12) put(onsets, t, rate, 3.0f);
    }
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.97);
}

TEST(TempoPath, TheBackbeatIsFoundBehindASwungOffBeat) {
    // 120 BPM with triplet swing: a bass note of 3 on every swung off-beat
    // (two thirds into the beat), a kick on beats 1 and 3 and a snare on 2
    // and 4 (2 in all bands, 4 in their own). The path sits on the bass,
    // and a quarter beat later is weaker, so it stays; half a beat from it
    // is a sixth of a beat (83 ms) past the drums, where no backbeat shows
    // (F 0). The off-beat tried for the backbeat lies where the onsets
    // within a sixth of a beat of half a beat are (off_beat): there the
    // snare marks 2 and 4.
    const double rate = 86.13;
    const std::vector<double> beats = grid(0.5, 0.5, 118);
    std::vector<float> all = silent_minute(rate), snare = all, low = all, level(all.size(), -20.0f);
    for (std::size_t k = 0; k < beats.size(); ++k) {
        put(all, beats[k] + 2.0 / 3.0 * 0.5, rate, 3.0f);
        put(low, beats[k] + 2.0 / 3.0 * 0.5, rate, 3.0f);
        put(all, beats[k], rate, 2.0f);
        put(k % 2 ? snare : low, beats[k], rate, 4.0f);
    }
    const Meter m = estimate_meter(OnsetSet{&all, &snare, &low, &level, rate});
    EXPECT_GT(m.backbeat, 0);
    std::vector<double> found;
    for (double f : track_beats(all, m.period, m.phase, rate)) found.push_back(f / rate);
    EXPECT_GE(score_beats(found, beats).f, 0.97) << m.bpm << " BPM, phase " << m.phase;
}

TEST(TempoPath, BeatsHoldTheirPhaseWhenALateBassLineComesIn) {
    // 120 BPM: an onset of 2 on every beat, 1 on the off-beat and one a
    // sixteenth late, of 1 for 30 s, then 2.5 (a bass line on the second
    // row of each beat). The looser path slides onto it (F 0.49); the
    // stiffer one, kept from where both agree (splice_paths), stays.
    const double rate = 86.13;
    const std::vector<double> beats = grid(0.5, 0.5, 118);
    std::vector<float> onsets = silent_minute(rate);
    for (double t : beats) {
        put(onsets, t, rate, 2.0f);
        put(onsets, t + 0.25, rate, 1.0f);
        put(onsets, t + 0.125, rate, t > 30 ? 2.5f : 1.0f);
    }
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.97);
}

TEST(TempoPath, BeatsFollowASlowDownBeyondTheGrid) {
    // slowing_minute() with an onset of 3 on every beat and 2 half-way
    // before the slow-down, the beats alone through it (as gl-117-dark's
    // end does). The held path loses the beats there (F 0.85); the
    // tempo-state path (tempo_state_path.h) follows them where it has.
    const double rate = 86.13;
    const std::vector<double> beats = slowing_minute();
    std::vector<float> onsets = silent_minute(rate);
    for (std::size_t k = 0; k + 1 < beats.size(); ++k) {
        put(onsets, beats[k], rate, 3.0f);
        if (beats[k] < 40) put(onsets, 0.5 * (beats[k] + beats[k + 1]), rate, 2.0f);
    }
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.97);
}

TEST(TempoPath, ASlowDownIsFollowedOnItsBeatsNotOnTheirEighths) {
    // slowing_minute()'s slow-down, now with the music going on through
    // it as in pachi-credits's ritardando: eighths of 2.5 and sixteenths
    // of 1 between the beats of 3, over a texture of 0.7 on every frame.
    // Summing onsets, a path that steps at about 2/3 of the slowed beat
    // meets beats and eighths by turns and, with more beats, sums more
    // than the path on the beats (F 0.88); each beat of the follower now
    // costs the mean onset, what a beat on a random frame would meet.
    const double rate = 86.13;
    const std::vector<double> beats = slowing_minute();
    std::vector<float> onsets = silent_minute(rate);
    const std::size_t slowed_from = 80, slowed_to = 98; // beat indices
    for (std::size_t i = std::size_t(40 * rate); i < std::size_t(beats[slowed_to] * rate); ++i) onsets[i] = 0.7f;
    for (std::size_t k = 0; k + 1 < beats.size(); ++k) {
        const bool slowed = k >= slowed_from && k < slowed_to;
        const double next = beats[k + 1] - beats[k];
        put(onsets, beats[k], rate, 3.0f);
        put(onsets, beats[k] + 0.5 * next, rate, slowed ? 2.5f : 1.0f);
        if (slowed)
            for (double q : {0.25, 0.75}) put(onsets, beats[k] + q * next, rate, 1.0f);
    }
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.97);
}

TEST(TempoPath, BeatsFollowAFinalRitardando) {
    // 120 BPM with onsets of 3 on the beats and 1 half-way, then the end
    // slows to 106 and 90 BPM (0.565 s, then 0.665 s, never within 5
    // frames of the held grid's beats), holds a chord for 3.3 s (a
    // fermata: only its vibrato, 1.2 every 0.3 s) and plays three more
    // beats, the music going on around the beats: an eighth of 2
    // half-way, a texture of 1 on every frame (pachi-credits's end). The
    // held path's beats there meet the texture, 0.58 of the typical beat:
    // not under half of it, so not lost by the rule for a slow-down within
    // the track (F 0.87); at the track's end the follower's stronger beats
    // are taken, and of them not those in the fermata (F 0.983 with them).
    const double rate = 86.13;
    std::vector<double> beats = grid(0.5, 0.5, 100);
    for (int k = 0; k < 10; ++k) beats.push_back(beats.back() + (k < 4 ? 0.565 : 0.665));
    const std::size_t held = beats.size() - 1; // the chord's beat
    beats.push_back(beats.back() + 3.3);
    for (int k = 0; k < 3; ++k) beats.push_back(beats.back() + 0.665);
    std::vector<float> onsets(std::size_t((beats.back() + 0.3) * rate), 0.0f);
    const std::size_t slowing = 99; // the beat index the ritardando starts after
    for (std::size_t i = std::size_t(beats[slowing] * rate); i < onsets.size(); ++i) onsets[i] = 1.0f;
    for (std::size_t k = 0; k < beats.size(); ++k) {
        put(onsets, beats[k], rate, 3.0f);
        if (k + 1 == beats.size() || k == held) continue;
        const double next = beats[k + 1] - beats[k];
        put(onsets, beats[k] + 0.5 * next, rate, k >= slowing ? 2.0f : 1.0f);
    }
    for (double t = beats[held] + 0.3; t < beats[held + 1] - 0.2; t += 0.3) put(onsets, t, rate, 1.2f);
    EXPECT_GE(tracked_f(onsets, beats, rate), 0.995);
}

TEST(TempoPath, NoBeatIsPutOnTheFilesEndForABeatAfterIt) {
    // 120 BPM, an onset of 3 on every beat up to 20 s and one of 2 between
    // the beats at 20.35 s (a note on the beat's last sixteenth), the file
    // cut at 20.45 s, just before the next beat. The path ends within half
    // a beat of the last onset; clamped to the file, its last beat landed
    // on the last frame (20.43 s, for the beat at 20.5 that the file does
    // not hold). Run on past the end, that beat falls after the cut and is
    // dropped.
    const double rate = 86.13;
    const std::vector<double> beats = grid(0.5, 0.5, 40);
    std::vector<float> onsets(std::size_t(20.45 * rate), 0.0f);
    for (double t : beats) put(onsets, t, rate, 3.0f);
    put(onsets, 20.35, rate, 2.0f);
    const std::vector<double> found = tracked_seconds(onsets, 0.5 * rate, rate);
    ASSERT_FALSE(found.empty());
    EXPECT_NEAR(found.back(), 20.0, 0.03);
    EXPECT_EQ(score_beats(found, beats).f, 1.0);
}

TEST(TempoPath, AnEvenPulseIsNotGroupedInThrees) {
    // Equal clicks at 375 BPM for a minute: two of them (187.5) or four
    // (93.75) make a beat; three (125, nearest the tempo prior) do not.
    const double rate = 86.13;
    std::vector<float> onsets(std::size_t(61 * rate), 0.0f), quiet(onsets.size(), 0.0f), level(onsets.size(), -20.0f);
    for (double t : grid(0.3, 60.0 / 375, 370)) onsets[std::size_t(std::lround(t * rate))] = 4.0f;
    const Meter m = estimate_meter(OnsetSet{&onsets, &quiet, &quiet, &level, rate});
    const bool binary = std::fabs(m.bpm / 187.5 - 1) < 0.03 || std::fabs(m.bpm / 93.75 - 1) < 0.03;
    EXPECT_TRUE(binary) << m.bpm << " BPM";
    // The measure behind it: three clicks repeat at a third, not at a half.
    const std::vector<double> r = autocorrelation(onsets.data(), int(onsets.size()), 200);
    const double pulse = 60.0 / 375 * rate;
    EXPECT_GT(ternary_excess(r, 3 * pulse), 0.5 * r[0]);
    EXPECT_EQ(ternary_excess(r, 2 * pulse), 0.0);
}

// score_beats, the F-measure every beat figure of the project rests on, on
// hand-made cases whose answers are known: exact, shifted inside and outside
// the 70 ms tolerance, double and half tempo, a true beat matched only once,
// empty lists.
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
