// libFuzzer target: the beat cache file (src/audio/beat_cache.*), the one
// binary format the demo reads back from disk besides OGG. A cache file may
// be truncated, stale or damaged by anything; whatever load_cached_beats()
// accepts must be a track the demo can use: finite fields, beats ascending,
// strengths in 0..1, energy in 0..1 everywhere. The fingerprint field (bytes
// 16..23) is rewritten to the one asked for, as a real lookup would match it,
// so mutations reach the checks behind it.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "audio/beat_cache.h"

namespace {

constexpr std::uint64_t kFingerprint = 0x0123456789abcdefull;

const std::string& cache_dir() {
    static const std::string dir = [] {
        char tmpl[] = "/tmp/fuzz_beat_cache.XXXXXX";
        const char* d = mkdtemp(tmpl);
        return std::string(d ? d : "/tmp");
    }();
    return dir;
}

bool usable(const tribbles::audio::BeatTrack& t) {
    if (!std::isfinite(t.duration_s) || t.duration_s < 0 || !std::isfinite(t.bpm) || !std::isfinite(t.backbeat) ||
        !std::isfinite(t.decay_s) || t.decay_s <= 0 || t.beats.size() != t.strength.size())
        return false;
    for (std::size_t i = 0; i < t.beats.size(); ++i)
        if (!std::isfinite(t.beats[i]) || (i && t.beats[i] <= t.beats[i - 1]) || !(t.strength[i] >= 0 && t.strength[i] <= 1))
            return false;
    const double probes[] = {-1.0, 0.0, 0.5 * t.duration_s, t.duration_s, t.beats.empty() ? 0.0 : t.beats.back()};
    for (double s : probes) {
        const float e = t.energy(s), b = t.last_beat_strength(s);
        if (!(e >= 0 && e <= 1) || !(b >= 0 && b <= 1)) return false;
    }
    return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> bytes(data, data + size);
    if (bytes.size() >= 24) std::memcpy(&bytes[16], &kFingerprint, 8);
    char name[40];
    std::snprintf(name, sizeof name, "/%016llx.beats", (unsigned long long)kFingerprint);
    const std::string path = cache_dir() + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (std::fclose(f) != 0 || !written) return 0;
    tribbles::audio::BeatTrack track;
    if (tribbles::audio::load_cached_beats(cache_dir(), kFingerprint, &track) && !usable(track))
        __builtin_trap(); // accepted a track the demo cannot use
    return 0;
}
