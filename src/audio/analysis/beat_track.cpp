#include "audio/analysis/beat_track.h"

#include <algorithm>
#include <cmath>

namespace tribbles::audio {

float BeatTrack::energy(double t) const {
    if (beats.empty() || !std::isfinite(t)) return 0.0f;
    // The first beat after t (rising towards it) and the one before (decaying).
    const auto next = std::upper_bound(beats.begin(), beats.end(), t);
    double e = 0;
    if (next != beats.end()) {
        const double d = *next - t; // > 0
        if (d < kAttackSeconds) {
            const double rise = 0.5 - 0.5 * std::cos(3.14159265358979323846 * (1.0 - d / kAttackSeconds));
            e = strength[std::size_t(next - beats.begin())] * rise;
        }
    }
    if (next != beats.begin()) {
        const std::size_t i = std::size_t(next - beats.begin()) - 1;
        e = std::max(e, strength[i] * std::exp(-(t - beats[i]) / decay_s));
    }
    return float(std::clamp(e, 0.0, 1.0));
}

float BeatTrack::last_beat_strength(double t) const {
    const auto next = std::upper_bound(beats.begin(), beats.end(), t);
    return next == beats.begin() ? 0.0f : strength[std::size_t(next - beats.begin()) - 1];
}

} // namespace tribbles::audio
