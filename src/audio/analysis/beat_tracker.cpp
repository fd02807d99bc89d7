#include "audio/analysis/beat_tracker.h"

#include "audio/analysis/tempo_path.h"
#include "audio/analysis/tempo_state_path.h"

#include <algorithm>
#include <cmath>

namespace tribbles::audio {
namespace {

// How strongly the tracker holds beat spacing to the period: the cost of a
// step d is kTightness * log(d / period)^2 against onsets of unit RMS (a
// drum hit is 4-8). With the tempo-varying grid following real tempo
// changes, the spacing can be held hard: drifting half a beat over eight
// beats (6% each) costs ~30, what the onsets of several beats bring, so the
// path keeps its phase through a section with off-beat accents instead of
// sliding onto them (300 let it slide: real-music corpus F* 0.849 -> 0.864,
// random grooves 5 -> 3 below F 0.9).
constexpr double kTightness = 1000;
// The final path is also found held twice as hard, and from where the two
// paths agree for kAgreeBeats beats on, the stiffer one is kept: a bass line
// a quarter beat off the rows let the looser path slide there after 40 s
// (freedroid-dreamfish-green_beret), while near the start, coming onto the
// rows from an off-beat intro, the looser path gets there sooner.
constexpr double kFinalTightness = 2000;
constexpr std::size_t kAgreeBeats = 16;
// Where the held path's beats meet onsets under kLostShare of its typical
// beat's (median) for two beats or more, it has lost the music (a slow-down
// beyond the grid); the tempo-state path's beats replace it there if theirs
// are kFollowGain times stronger. 0.7 instead of 0.5 also replaced held
// beats in quiet passages of ironseed-combat and pekka-kana-2-intro.
constexpr double kLostShare = 0.5, kFollowGain = 1.5;
// Music slows at its end (a final ritardando, a fermata: Sundberg and
// Verrillo, "On the anatomy of the retard", JASA 1980; Friberg and Sundberg,
// JASA 1999) more than anywhere else: where the follower leaves the held
// beats for the rest of the track, held beats under kEndLostShare of the
// typical beat's are lost if the follower's are stronger at all
// (pachi-credits's held beats there: 0.58 of the typical beat, the
// follower's 1.46 times theirs), and of its beats those under the same
// share are left out (a fermata). Shares 0.6-1.0 with gains 1.0-1.4 move
// credits alone (F 0.892 -> 0.986-0.991); 0.5 or a gain of 1.5, no track.
constexpr double kEndLostShare = 0.7, kEndFollowGain = 1.0;
// The tempo-state path: a change of interval from beat to beat costs
// 100 log(ratio)^2; leaving the grid's period costs 100 log(ratio)^2 up to
// 4% and no more beyond (a slow-down is followed, not fought). Changes or
// grid at 300 followed less of gl-117-dark's slow-down (F 0.93, not 0.97).
// Each beat costs the mean onset: at half of it a ritardando over dense
// eighths was still followed on 2/3 of its beat
// (TempoPath.ASlowDownIsFollowedOnItsBeatsNotOnTheirEighths).
constexpr TempoStateCosts kFollowCosts{100, 100, 0.04 * 0.04, 1.0};
// The follower is found from this many held beats before a run of weak
// beats to as many after it.
constexpr std::size_t kFollowMargin = 16;
// A backbeat: in the median bar, the snare beats clear the two others by
// this share of the stronger snare beat ...
constexpr double kBackbeatContrast = 0.2;
// ... and by this many RMS of the snare envelope (hi-hat flicker between
// silences is not a backbeat) ...
constexpr double kBackbeatMinimum = 1.0;
// ... while the snare beats are not also the ones with more kick and bass
// (at twice the tempo the "other beats" are off-beats, weaker in all bands).
constexpr double kBackbeatLowBias = 0.25;
// Bars this far below the loud parts of the piece are not judged.
constexpr float kQuietBarDb = 12;
// Period candidates: this many autocorrelation peaks, each with its octaves.
constexpr int kPeakCandidates = 4;
// A period whose third repeats more than its half groups a faster pulse in
// threes: it loses this much of its score per unit of the excess (against
// unit-RMS onsets, where a clear beat's autocorrelation is 0.5-0.9).
constexpr double kTernaryPenalty = 0.5;
// The backbeat chooses among the levels the periodicity supports: those
// whose periodicity_score is at least this share of the best peak's (a
// 3:2 level of a swung beat showed a "backbeat" with 2/3 of the periodicity).
constexpr double kLevelScoreShare = 0.75;

// The centre of the tempo prior. Listeners tap most readily near 120 BPM
// (Moelants 2002); measured on the real-music corpus, a prior centred higher
// picks the annotated octave of fast game music (four rows a beat: often
// 150-190 BPM) more often: mean F 0.812 at 120, 0.847 at 140, 0.854 at
// 145-150, 0.848 at 160 (where 100 BPM tracks go double). With the ternary
// penalty, the higher prior no longer turns 125 BPM tracks into 3:2 errors.
constexpr double kPreferredBpm = 145;

// A log-normal weight around kPreferredBpm, one octave wide, that ranks
// tempo octaves when nothing else does.
double tempo_prior(double period, double frame_rate) {
    const double octaves = std::log2(period * kPreferredBpm / (60.0 * frame_rate));
    return std::exp(-0.5 * octaves * octaves);
}

// How well `period` explains the onsets' periodicity as a beat: the comb
// over its multiples, less a penalty where it is three beats of a faster
// pulse rather than two (tempo_path.h's ternary_excess): the 3:2 relative of
// the beat (125 BPM over an eighth-note pulse at 375) otherwise wins on the
// tempo prior alone.
double periodicity_score(const std::vector<double>& r, double period) {
    return comb_score(r, period) - kTernaryPenalty * ternary_excess(r, period);
}

// ... and weighted by the tempo prior: how a listener would rank it.
double tempo_score(const std::vector<double>& r, double period, double frame_rate) {
    return periodicity_score(r, period) * tempo_prior(period, frame_rate);
}

// The vertex of the parabola through (-1, a), (0, b), (1, c), in -0.5..0.5
// (0 where the three do not bend down): sub-frame peak positions.
double parabola_vertex(double a, double b, double c) {
    const double curvature = a - 2 * b + c;
    return curvature < 0 ? std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5) : 0.0;
}

// Fractional position of the peak of r near `lag` (+-radius).
double refine_peak(const std::vector<double>& r, double lag, int radius) {
    const int c = int(std::lround(lag));
    int best = std::clamp(c, 1, int(r.size()) - 2);
    for (int l = c - radius; l <= c + radius; ++l)
        if (l > 0 && l + 1 < int(r.size()) && r[std::size_t(l)] > r[std::size_t(best)]) best = l;
    return best + parabola_vertex(r[std::size_t(best - 1)], r[std::size_t(best)], r[std::size_t(best + 1)]);
}

// The square root of each value, rescaled to unit RMS: what the beats are
// placed on. Compressed, a part that is there on every beat outweighs a few
// loud hits between the beats (the summed strength along a beat grid moves
// from the mean towards the median of what it meets): mean F on the
// real-music corpus 0.854 -> 0.862, F* 0.908 -> 0.915 (log(1 + x) and a
// clip at 2 RMS did no better). Compressing the onset function is common
// practice (log compression in Klapuri, "Sound onset detection by applying
// psychoacoustic knowledge", ICASSP 1999, and in Grosche and Müller, IEEE
// TASLP 2011).
std::vector<float> compressed(const std::vector<float>& x) {
    std::vector<float> out(x.size());
    double sum2 = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        out[i] = std::sqrt(std::max(0.0f, x[i]));
        sum2 += double(out[i]) * out[i];
    }
    const double rms = std::sqrt(sum2 / double(std::max<std::size_t>(1, x.size())));
    if (rms > 0)
        for (float& v : out) v = float(v / rms);
    return out;
}

// Moves each beat to the onset peak within +-radius frames, to sub-frame
// precision.
void snap_to_peaks(const std::vector<float>& o, std::vector<double>& beats, int radius) {
    const int n = int(o.size());
    for (double& b : beats) {
        const int c = int(std::lround(b));
        int j = std::clamp(c, 0, n - 1);
        for (int k = c - radius; k <= c + radius; ++k)
            if (k >= 0 && k < n && o[std::size_t(k)] > o[std::size_t(j)]) j = k;
        if (j <= 0 || j + 1 >= n || o[std::size_t(j)] <= 0) continue; // no onset here: keep the grid
        b = j + parabola_vertex(o[std::size_t(j - 1)], o[std::size_t(j)], o[std::size_t(j + 1)]);
    }
}

// The dynamic-programming path (Ellis 2007): beat frames maximising the
// onset strength at the beats (of `scored`, or of `o` where that is null)
// minus the spacing cost, from the first to the last clear onset of `o`. The
// spacing is held to the period at each frame (`periods`, tempo_path.h), or
// to `period` throughout where it is empty.
std::vector<double> dp_path(const std::vector<float>& o, double period, double tightness = kTightness,
                            const std::vector<float>& periods = {}, const std::vector<float>* scored = nullptr) {
    const int n = int(o.size());
    std::vector<double> beats;
    if (n == 0 || period < 2) return beats;
    // Where the music is: from the first to the last clear onset (one RMS
    // above zero). Beats are not invented in the silence around it.
    int first = 0, last = n - 1;
    while (first < n && o[std::size_t(first)] < 1.0f) ++first;
    while (last > first && o[std::size_t(last)] < 1.0f) --last;
    if (first >= n) return beats;

    double longest = period;
    for (float p : periods) longest = std::max(longest, double(p));
    std::vector<double> log_d(std::size_t(std::ceil(2 * longest)) + 1, 0.0);
    for (std::size_t d = 1; d < log_d.size(); ++d) log_d[d] = std::log(double(d));
    // The path runs on past the file's end, over frames with no onsets, up
    // to half a beat after the last onset: a beat that belongs after the
    // cut is placed there, and dropped, rather than pulled onto the last
    // frame (where a file cut just before a beat had one for nothing).
    const int start = std::max(0, first - int(period / 2));
    const int stop = last + int(period / 2);
    std::vector<double> score(std::size_t(stop + 1), 0.0);
    std::vector<int> back(std::size_t(stop + 1), -1);
    const std::vector<float>& on = scored ? *scored : o;
    for (int i = start; i <= stop; ++i) {
        const int k = std::min(i, n - 1);
        const double p = periods.empty() ? period : double(periods[std::size_t(k)]), log_p = std::log(p);
        const int lo = std::max(1, int(std::floor(p / 2))), hi = int(std::ceil(2 * p));
        double best = 0; // a path may start at any frame
        int arg = -1;
        for (int d = lo; d <= hi && i - d >= start; ++d) {
            const double x = log_d[std::size_t(d)] - log_p;
            const double v = score[std::size_t(i - d)] - tightness * x * x;
            if (v > best) best = v, arg = i - d;
        }
        score[std::size_t(i)] = (i < n ? on[std::size_t(i)] : 0.0f) + best;
        back[std::size_t(i)] = arg;
    }
    // The path ends on the best-scoring frame within half a beat of the last onset.
    int end = stop;
    for (int i = std::max(start, last - int(period / 2)); i <= stop; ++i)
        if (score[std::size_t(i)] > score[std::size_t(end)]) end = i;
    for (int i = end; i >= 0; i = back[std::size_t(i)])
        if (i < n) beats.push_back(i);
    std::reverse(beats.begin(), beats.end());
    return beats;
}

// Where two paths share a beat (within a frame) from loose[i] on: the index
// into `stiff`, or stiff.size().
std::size_t shared_beat(const std::vector<double>& loose, std::size_t i, const std::vector<double>& stiff) {
    const auto j = std::size_t(std::lower_bound(stiff.begin(), stiff.end(), loose[i] - 1.0) - stiff.begin());
    return j < stiff.size() && std::fabs(stiff[j] - loose[i]) <= 1.0 ? j : stiff.size();
}

// The loose path up to the first beat from which both paths agree for
// kAgreeBeats beats, the stiff one from there; the loose one where they never do.
std::vector<double> splice_paths(const std::vector<double>& loose, const std::vector<double>& stiff) {
    for (std::size_t i = 0; i + kAgreeBeats <= loose.size(); ++i) {
        const std::size_t j = shared_beat(loose, i, stiff);
        std::size_t k = 0;
        while (k < kAgreeBeats && j + k < stiff.size() && std::fabs(stiff[j + k] - loose[i + k]) <= 1.0) ++k;
        if (k < kAgreeBeats) continue;
        std::vector<double> out(loose.begin(), loose.begin() + std::ptrdiff_t(i));
        out.insert(out.end(), stiff.begin() + std::ptrdiff_t(j), stiff.end());
        return out;
    }
    return loose;
}

// The beats moved later by `fraction` of each beat interval (one more,
// extrapolated, before the first).
std::vector<double> shift_beats(const std::vector<double>& beats, double period, double fraction) {
    std::vector<double> out;
    if (beats.empty() || fraction == 0) return beats;
    const double before = beats.front() - (1 - fraction) * period;
    if (before >= 0) out.push_back(before);
    for (std::size_t k = 0; k + 1 < beats.size(); ++k) out.push_back(beats[k] + fraction * (beats[k + 1] - beats[k]));
    return out;
}

// The envelope's peak (+-1 frame) at a beat.
float peak_at(const std::vector<float>& x, double beat) {
    const int i = int(std::lround(beat));
    float peak = 0;
    for (int d = -1; d <= 1; ++d)
        if (i + d >= 0 && i + d < int(x.size())) peak = std::max(peak, x[std::size_t(i + d)]);
    return peak;
}

// The median of the envelope's peaks at the beats: the typical beat's onset.
double median_peak(const std::vector<float>& x, const std::vector<double>& beats) {
    std::vector<float> v;
    for (double b : beats) v.push_back(peak_at(x, b));
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// Beat frames `path` meets from `a` to `b` (exclusive, +-1.5 frames kept out).
std::vector<double> beats_between(const std::vector<double>& path, double a, double b) {
    std::vector<double> out;
    for (double x : path)
        if (x > a + 1.5 && x < b - 1.5) out.push_back(x);
    return out;
}

// Whether most intervals of `beats` (after `before`, the beat before them)
// leave the grid's period by more than the follower's free 4%: the follower
// follows a tempo the grid does not have there, not another phase of it.
bool off_the_grid(const std::vector<double>& beats, double before, const std::vector<float>& periods) {
    std::size_t off = 0;
    for (std::size_t k = 0; k < beats.size(); ++k) {
        const double from = k ? beats[k - 1] : before;
        if (from < 0) continue;
        const double p = periods[std::size_t(std::lround(beats[k]))];
        off += std::fabs(std::log((beats[k] - from) / p)) > std::sqrt(kFollowCosts.anchor_cap);
    }
    return 2 * off > beats.size();
}

// Whether `path` has a beat within 1.5 frames of b.
bool has_beat(const std::vector<double>& path, double b) {
    const auto it = std::lower_bound(path.begin(), path.end(), b - 1.5);
    return it != path.end() && std::fabs(*it - b) <= 1.5;
}

// Whether the follower's `theirs` should replace the held `mine` (the beat
// before them: `before`): the held beats' median onset under `share` of
// `typical`, the follower's `gain` times stronger, off the grid.
bool follower_wins(const std::vector<float>& scored, const std::vector<float>& periods,
                   const std::vector<double>& mine, const std::vector<double>& theirs, double before,
                   double typical, double share, double gain) {
    const double m = median_peak(scored, mine);
    return mine.size() >= 2 && !theirs.empty() && m < share * typical && median_peak(scored, theirs) > gain * m &&
           off_the_grid(theirs, before, periods);
}

// `held` with its lost stretches taken from `follower`: runs of held beats
// with no follower beat within 1.5 frames, between beats where the two
// agree, whose median onset is under kLostShare of `typical`, where the
// follower leaves the grid.
std::vector<double> replace_lost(const std::vector<float>& scored, const std::vector<float>& periods,
                                 const std::vector<double>& held, const std::vector<double>& follower,
                                 double typical) {
    auto agrees = [&](double b) { return has_beat(follower, b); };
    std::vector<double> out;
    for (std::size_t i = 0, j = 0; i < held.size(); i = j) {
        if (agrees(held[i])) {
            out.push_back(held[i]);
            j = i + 1;
            continue;
        }
        for (j = i; j < held.size() && !agrees(held[j]);) ++j;
        const std::vector<double> mine(held.begin() + std::ptrdiff_t(i), held.begin() + std::ptrdiff_t(j));
        const double before = out.empty() ? -1e300 : out.back();
        const std::vector<double> theirs = beats_between(follower, before, j < held.size() ? held[j] : 1e300);
        const bool lost = follower_wins(scored, periods, mine, theirs, before, typical, kLostShare, kFollowGain);
        out.insert(out.end(), lost ? theirs.begin() : mine.begin(), lost ? theirs.end() : mine.end());
    }
    return out;
}

// `beats` (ending the track) with its end taken from `follower` where the
// music slows to its end: after the last beat the two share, by the end
// rule (kEndLostShare). A follower that comes back onto the held beats
// before the end (pekka-kana-2-intro's last note) was a syncopation. Of
// the follower's beats, those the music marks by the same measure are
// kept: a ritardando ends in a held note (a fermata), where nobody taps,
// and the follower's intervals cannot span it.
std::vector<double> follow_the_ending(const std::vector<float>& scored, const std::vector<float>& periods,
                                      const std::vector<double>& beats, const std::vector<double>& follower,
                                      double typical) {
    std::size_t from = beats.size(); // beats[from - 1]: the last beat the two share
    while (from > 0 && !has_beat(follower, beats[from - 1])) --from;
    if (from >= beats.size() || from == 0) return beats;
    const std::vector<double> mine(beats.begin() + std::ptrdiff_t(from), beats.end());
    const std::vector<double> theirs = beats_between(follower, beats[from - 1], 1e300);
    if (!follower_wins(scored, periods, mine, theirs, beats[from - 1], typical, kEndLostShare, kEndFollowGain))
        return beats;
    std::vector<double> out(beats.begin(), beats.begin() + std::ptrdiff_t(from));
    for (double b : theirs)
        if (peak_at(scored, b) >= kEndLostShare * typical) out.push_back(b);
    return out;
}

// Where the held path may have lost the music: runs of two or more held
// beats whose onsets are under kLostShare of its typical beat's, widened
// by kFollowMargin beats each side (for the follower to lock on), and the
// last 2 kFollowMargin beats (where the music may slow to its end), merged
// where they overlap. Pairs of held-beat indices [first, last].
std::vector<std::pair<std::size_t, std::size_t>> weak_windows(const std::vector<float>& scored,
                                                              const std::vector<double>& held, double typical) {
    std::vector<std::pair<std::size_t, std::size_t>> windows;
    for (std::size_t a = 0, b = 0; a < held.size(); a = std::max(a + 1, b)) {
        for (b = a; b < held.size() && peak_at(scored, held[b]) < kLostShare * typical;) ++b;
        if (b - a < 2) continue;
        const std::size_t first = a > kFollowMargin ? a - kFollowMargin : 0;
        const std::size_t last = std::min(held.size() - 1, b - 1 + kFollowMargin);
        if (!windows.empty() && first <= windows.back().second) windows.back().second = last;
        else windows.push_back({first, last});
    }
    if (held.size() < 2) return windows;
    const std::size_t end_first = held.size() > 2 * kFollowMargin ? held.size() - 2 * kFollowMargin : 0;
    if (!windows.empty() && end_first <= windows.back().second) windows.back().second = held.size() - 1;
    else windows.push_back({end_first, held.size() - 1});
    return windows;
}

// The held path, with the tempo-state path (tempo_state_path.h) followed
// where the held one has lost the music; the follower is only found around
// runs of weak held beats, where it may be kept.
std::vector<double> follow_where_lost(const std::vector<float>& scored, const std::vector<float>& periods,
                                      double period, const std::vector<double>& held) {
    const double typical = median_peak(scored, held);
    std::vector<double> out;
    std::size_t next = 0; // held beats before it are placed
    for (const auto& [first, last] : weak_windows(scored, held, typical)) {
        out.insert(out.end(), held.begin() + std::ptrdiff_t(next), held.begin() + std::ptrdiff_t(first));
        const std::vector<double> follower =
            tempo_state_path(scored, periods, period, int(held[first]), int(held[last]), kFollowCosts);
        std::vector<double> local =
            replace_lost(scored, periods,
                         {held.begin() + std::ptrdiff_t(first), held.begin() + std::ptrdiff_t(last + 1)}, follower,
                         typical);
        if (last + 1 == held.size()) local = follow_the_ending(scored, periods, local, follower, typical);
        out.insert(out.end(), local.begin(), local.end());
        next = last + 1;
    }
    out.insert(out.end(), held.begin() + std::ptrdiff_t(next), held.end());
    return out;
}

// The strongest onset within `reach` frames of each beat: the median of
// those peaks, and the median of where they lie against the beats (frames).
std::pair<double, double> slot_peaks(const std::vector<float>& x, const std::vector<double>& beats, int reach) {
    std::vector<float> peaks;
    std::vector<double> offsets;
    for (double b : beats) {
        const int c = int(std::lround(b));
        int arg = -1;
        for (int i = std::max(0, c - reach); i <= c + reach && i < int(x.size()); ++i)
            if (arg < 0 || x[std::size_t(i)] > x[std::size_t(arg)]) arg = i;
        if (arg < 0) continue;
        peaks.push_back(x[std::size_t(arg)]);
        offsets.push_back(arg - b);
    }
    if (peaks.empty()) return {0, 0};
    const std::size_t mid = peaks.size() / 2;
    std::nth_element(peaks.begin(), peaks.begin() + std::ptrdiff_t(mid), peaks.end());
    std::nth_element(offsets.begin(), offsets.begin() + std::ptrdiff_t(mid), offsets.end());
    return {peaks[mid], offsets[mid]};
}

// The fraction of a beat (0, or near 1/4 or 3/4) by which moving the path
// puts its typical beat on the strongest onsets (compressed: `scored`). The
// path sums the onsets it meets, so a few loud syncopations a sixteenth
// before or after the beat can hold it there though most beats are weaker
// there: the median says where most beats are. Each candidate is judged by
// the strongest onset in its sixteenth slot, and a move goes to where those
// onsets lie: swing puts the off-beat eighth a sixth of a beat late, and a
// path held there by an off-beat bass has the beat a third of a beat later,
// not a quarter. Half a beat is not tried here: on and off the beat both
// carry the eighth-note pulse, and the backbeat decides.
double quarter_phase(const std::vector<float>& scored, const std::vector<double>& path, double period) {
    const int reach = std::max(1, int(period / 8)); // a sixteenth's slot
    double best = 0, best_median = slot_peaks(scored, path, reach).first;
    for (double fraction : {0.25, 0.75}) {
        const auto [m, offset] = slot_peaks(scored, shift_beats(path, period, fraction), reach);
        if (m > best_median) best = fraction + offset / period, best_median = m;
    }
    return best;
}

// Where the other eighth of the beat lies after the path, as a fraction of
// a beat: half a beat, moved to where the strongest onsets within a sixth
// of a beat of it lie. Triplet swing puts the off-beat a sixth of a beat
// late, so from a path held on a swung off-beat the beat comes a sixth of
// a beat before half a beat on.
double off_beat(const std::vector<float>& scored, const std::vector<double>& path, double period) {
    const double offset = slot_peaks(scored, shift_beats(path, period, 0.5), std::max(1, int(period / 6))).second;
    return 0.5 + offset / period;
}

// Backbeat of one bar (4 beats from `first`): how far the weaker of the two
// snare beats stands above the stronger of the two others, in units of the
// snare envelope's RMS; 0 unless that is a clear share of the snare beats.
double bar_backbeat(const OnsetSet& env, const std::vector<double>& beats, std::size_t first) {
    double s[4], l[4];
    for (std::size_t k = 0; k < 4; ++k) {
        s[k] = peak_at(*env.snare, beats[first + k]);
        l[k] = peak_at(*env.low, beats[first + k]);
    }
    double best = 0;
    for (int parity = 0; parity < 2; ++parity) { // snares on beats {1,3} or {0,2} of the four
        const int p0 = 1 - parity, p1 = 3 - parity, q0 = parity, q1 = parity + 2;
        const double snare_high = std::max(s[p0], s[p1]);
        if (snare_high <= 0) continue;
        const double lp = l[p0] + l[p1], lq = l[q0] + l[q1];
        if (lp + lq > 0 && (lp - lq) / (lp + lq) > kBackbeatLowBias) continue;
        const double lead = std::min(s[p0], s[p1]) - std::max(s[q0], s[q1]);
        if (lead < kBackbeatContrast * snare_high) continue;
        // Kick and bass on the other beats (1 and 3) confirm the phase.
        best = std::max(best, lead + 0.5 * std::max(0.0, lq - lp));
    }
    return best;
}

} // namespace

std::vector<float> normalise_onsets(const std::vector<float>& flux, double frame_rate) {
    const std::size_t n = flux.size();
    std::vector<float> out(n, 0.0f);
    if (n == 0) return out;
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + flux[i];
    const std::size_t half = std::size_t(std::max(1.0, 0.25 * frame_rate));
    double sum2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = i > half ? i - half : 0, b = std::min(n, i + half + 1);
        const double mean = (prefix[b] - prefix[a]) / double(b - a);
        out[i] = float(std::max(0.0, flux[i] - mean));
        sum2 += double(out[i]) * out[i];
    }
    const double rms = std::sqrt(sum2 / double(n));
    if (rms > 0)
        for (float& v : out) v = float(v / rms);
    return out;
}

double backbeat_strength(const OnsetSet& env, const std::vector<double>& beats) {
    // Bars are judged one by one, so a fill or a beat the tracker skipped
    // (which shifts the count) only costs its own bars, and only where the
    // band plays: bars more than kQuietBarDb below the loud parts (an intro,
    // a break) are left out, their quiet hi-hats and pads would count as
    // much as the drums (the envelopes are loudness-normalised). The median
    // says what most of the piece does.
    const std::vector<float>& level = *env.level_db;
    std::vector<float> sorted(level);
    const std::size_t loud_rank = sorted.size() * 9 / 10;
    if (sorted.empty()) return 0;
    std::nth_element(sorted.begin(), sorted.begin() + loud_rank, sorted.end());
    const float loud = sorted[loud_rank];
    std::vector<double> bars;
    for (std::size_t first = 0; first + 4 <= beats.size(); first += 4) {
        const std::size_t a = std::size_t(std::max(0.0, beats[first])), b = std::min(level.size(), std::size_t(beats[first + 3]) + 1);
        float bar_level = -1000;
        for (std::size_t i = a; i < b; ++i) bar_level = std::max(bar_level, level[i]);
        if (bar_level < loud - kQuietBarDb) continue;
        bars.push_back(bar_backbeat(env, beats, first));
    }
    if (bars.size() < 3) return 0;
    std::nth_element(bars.begin(), bars.begin() + bars.size() / 2, bars.end());
    const double median = bars[bars.size() / 2];
    return median >= kBackbeatMinimum ? median : 0;
}

namespace {

// 1. Candidate periods: the autocorrelation peaks that best explain the
//    periodicity with their multiples (comb_score: the beat's multiples fill
//    the bar, a 3:2 relative's do not) under the tempo prior, best first, each
//    refined to sub-frame precision on its fourth multiple (where a lag error
//    is a quarter as large). Pairs of (score, period).
std::vector<std::pair<double, double>> tempo_peaks(const std::vector<double>& r, double lo, double hi, double rate) {
    std::vector<std::pair<double, double>> peaks;
    for (int c = std::max(2, int(std::ceil(lo))); c <= int(hi); ++c)
        if (r[std::size_t(c)] >= r[std::size_t(c - 1)] && r[std::size_t(c)] > r[std::size_t(c + 1)])
            peaks.push_back({tempo_score(r, c, rate), double(c)});
    if (peaks.empty()) peaks.push_back({0.0, rate * 0.5});
    std::sort(peaks.begin(), peaks.end(), [](auto& a, auto& b) { return a.first > b.first; });
    peaks.resize(std::min<std::size_t>(peaks.size(), kPeakCandidates));
    for (auto& p : peaks) {
        const double four = refine_peak(r, 4 * p.second, 3) / 4;
        if (std::fabs(four - p.second) < 1.0) p.second = four;
    }
    return peaks;
}

// A metrical level tried in step 2: its period, phase (0 or the off-beat) and
// how clear a backbeat its beats show.
struct Level {
    double period, phase, backbeat;
};

// 2. The metrical level and phase. Autocorrelation cannot tell 70 from 140
//    BPM, or 90 from 180: every multiple of the beat repeats too; and
//    off-beat bass or hi-hats can outweigh the beats in the onsets. In rock,
//    pop, funk, hip-hop and dance music the snare or clap marks beats 2 and
//    4, so among the candidates and their octaves, at both phases, the beat
//    sequence with the clearest backbeat is the one a drummer would count
//    (Goto, "An audio-based real-time beat tracking system for music with or
//    without drum-sounds", J. New Music Research 2001, used the same cue).
//    Without one, the prior's choice stands. These are every level that shows
//    a backbeat.
std::vector<Level> backbeat_levels(const OnsetSet& env, const std::vector<std::pair<double, double>>& peaks,
                                   double lo, double hi, const std::vector<double>& r) {
    const std::vector<float>& o = *env.all;
    const std::vector<float> scored = compressed(o);
    std::vector<Level> levels;
    const double first = peaks.front().second;
    std::vector<double> candidates;
    // The strongest peak with its octaves and its 3:2 relatives (dotted
    // and triplet rhythms put autocorrelation peaks at 2/3 or 3/4 of the
    // beat), the other peaks with their octaves.
    for (double f : {1.0, 0.5, 2.0, 1.5, 2.0 / 3.0, 0.75, 4.0 / 3.0, 3.0, 1.0 / 3.0}) candidates.push_back(first * f);
    for (std::size_t i = 1; i < peaks.size(); ++i)
        for (double f : {1.0, 0.5, 2.0}) candidates.push_back(peaks[i].second * f);
    const double best_periodicity = periodicity_score(r, first);
    std::vector<double> tried;
    for (double period : candidates) {
        if (period < lo * 0.97 || period > hi * 1.03) continue;
        bool seen = false;
        for (double t : tried) seen |= std::fabs(t / period - 1) < 0.03;
        if (seen) continue;
        tried.push_back(period);
        if (periodicity_score(r, period) < kLevelScoreShare * best_periodicity) continue;
        const std::vector<double> raw = dp_path(o, period);
        const std::vector<double> path = shift_beats(raw, period, quarter_phase(scored, raw, period));
        // The path may sit on the off-beat when off-beat parts outweigh the
        // beats: try both. (Quarter-beat shifts found "backbeats" in real
        // music's syncopations and put the beats between the rows.)
        for (double phase : {0.0, off_beat(scored, path, period)}) {
            const double b = backbeat_strength(env, shift_beats(path, period, phase));
            if (b > 0) levels.push_back({period, phase, b});
        }
    }
    return levels;
}

// The clearest backbeat wins; but a backbeat recurs at three times its period
// (snares on beats 2 and 4 of 12 fall on "beats" 1 and 3 of 4), so a level a
// third as long with at least half the clarity is the beat. Null: none.
const Level* pick_level(const std::vector<Level>& levels) {
    const Level* best = nullptr;
    for (const Level& l : levels)
        if (!best || l.backbeat > best->backbeat) best = &l;
    if (!best) return nullptr;
    const Level* third = nullptr;
    for (const Level& l : levels)
        if (std::fabs(l.period * 3 / best->period - 1) < 0.03 && l.backbeat >= 0.5 * best->backbeat &&
            (!third || l.backbeat > third->backbeat))
            third = &l;
    return third ? third : best;
}

} // namespace

Meter estimate_meter(const OnsetSet& env) {
    const std::vector<float>& o = *env.all;
    const double rate = env.frame_rate;
    const double lo = rate * 60.0 / kMaxBpm, hi = rate * 60.0 / kMinBpm;
    const std::vector<double> r = autocorrelation(o.data(), int(o.size()), int(std::ceil(4 * hi)) + 2);
    Meter m;
    m.period = rate * 0.5;
    if (r[0] <= 0) { // no onsets at all
        m.bpm = 120;
        return m;
    }
    const std::vector<std::pair<double, double>> peaks = tempo_peaks(r, lo, hi, rate);
    m.period = peaks.front().second;
    const std::vector<Level> levels = backbeat_levels(env, peaks, lo, hi, r);
    if (const Level* best = pick_level(levels)) {
        m.period = best->period;
        m.phase = best->phase;
        m.backbeat = best->backbeat;
    }
    m.bpm = 60.0 * rate / m.period;
    return m;
}

std::vector<double> track_beats(const std::vector<float>& o, double period, double phase, double frame_rate) {
    const std::vector<float> periods = local_periods(o, period, frame_rate);
    const std::vector<float> scored = compressed(o);
    const std::vector<double> held = splice_paths(dp_path(o, period, kTightness, periods, &scored),
                                                  dp_path(o, period, kFinalTightness, periods, &scored));
    const std::vector<double> path = follow_where_lost(scored, periods, period, held);
    const double fraction = std::fmod(quarter_phase(scored, path, period) + phase, 1.0);
    std::vector<double> beats = shift_beats(path, period, fraction);
    // The grid's frames are whole; the onsets are not.
    snap_to_peaks(o, beats, fraction != 0 ? 2 : 1);
    return beats;
}

} // namespace tribbles::audio
