// Beat-tracking accuracy as music-information retrieval measures it (the
// definitions of mir_eval and MIREX; Davies, Degara and Plumbley, "Evaluation
// methods for musical audio beat tracking algorithms", QMUL tech. report
// C4DM-TR-09-06, 2009):
//  - F-measure: a detected beat is a hit if it lies within +-70 ms of a true
//    beat not matched yet; F = 2PR/(P+R).
//  - CMLt / AMLt (Hainsworth 2004, Klapuri et al. 2006): the share of beats
//    that lie within 17.5% of the beat interval of a true beat with an
//    interval within 17.5% of the true one; CML at the annotated level, AML
//    the best of the annotated level, the off-beat, double tempo and both
//    phases of half tempo.
//  - P-score (McKinney et al. 2007): detected and true beats within 20% of
//    the median true interval of each other, over the larger beat count.
//  - Tempo: the tracker's BPM within 4% of the true one (annotated), or of
//    2, 3, 1/2 or 1/3 of it (allowed octaves; Gouyon et al. 2006).
#pragma once
#include <vector>

namespace tribbles::audio {

struct BeatScore {
    double f = 0, precision = 0, recall = 0;
    int hits = 0, detected = 0, truth = 0;
};

// Both lists sorted ascending, in seconds.
BeatScore score_beats(const std::vector<double>& detected, const std::vector<double>& truth,
                      double tolerance_s = 0.07);

struct BeatEvaluation {
    double f = 0;          // F-measure at the annotated level
    double f_allowed = 0;  // best F of the annotated level, double tempo, both half-tempo phases
    double cmlt = 0, amlt = 0, p_score = 0;
    bool tempo_annotated = false, tempo_allowed = false;
    double true_bpm = 0;   // 60 / median true interval
};

// Beats before `skip_s` are left out of both lists (the tracker's start-up;
// MIREX skips 5 s). `detected_bpm` is the tracker's tempo.
BeatEvaluation evaluate_beats(const std::vector<double>& detected, const std::vector<double>& truth, double detected_bpm,
                              double skip_s = 5.0);

// The annotations at double tempo (midpoints inserted), half tempo from the
// first (`phase` 0) or the second beat (1), and on the off-beats.
std::vector<double> double_tempo(const std::vector<double>& beats);
std::vector<double> half_tempo(const std::vector<double>& beats, int phase);
std::vector<double> off_beats(const std::vector<double>& beats);

// CMLt of `detected` against one annotation sequence.
double continuity_total(const std::vector<double>& detected, const std::vector<double>& truth);
double p_score(const std::vector<double>& detected, const std::vector<double>& truth);

} // namespace tribbles::audio
