#include "audio/beat_cache.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace tribbles::audio {
namespace {

constexpr char kMagic[8] = {'T', 'R', 'B', 'E', 'A', 'T', 'S', '\n'};

struct Header {
    char magic[8];
    std::uint32_t version, count;
    std::uint64_t fingerprint;
    double duration_s, bpm, backbeat, decay_s;
};

std::string cache_file(const std::string& dir, std::uint64_t fingerprint) {
    char name[40];
    std::snprintf(name, sizeof name, "/%016llx.beats", (unsigned long long)fingerprint);
    return dir + name;
}

bool make_dirs(const std::string& dir) {
    for (std::size_t i = 1; i <= dir.size(); ++i)
        if (i == dir.size() || dir[i] == '/') {
            const std::string part = dir.substr(0, i);
            if (::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
        }
    return true;
}

} // namespace

std::string beat_cache_dir() {
    if (const char* d = std::getenv("TRIBBLES_CACHE_DIR"); d && *d) return d;
    if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/tribbles";
    if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/tribbles";
    return {};
}

bool load_cached_beats(const std::string& dir, std::uint64_t fingerprint, BeatTrack* track) {
    if (dir.empty()) return false;
    std::FILE* f = std::fopen(cache_file(dir, fingerprint).c_str(), "rb");
    if (!f) return false;
    Header h;
    bool ok = std::fread(&h, sizeof h, 1, f) == 1 && std::memcmp(h.magic, kMagic, 8) == 0 &&
              h.version == kAnalysisVersion && h.fingerprint == fingerprint && h.count < (1u << 24) &&
              std::isfinite(h.duration_s) && h.duration_s >= 0 && std::isfinite(h.bpm) && h.bpm > 0 &&
              std::isfinite(h.backbeat) && std::isfinite(h.decay_s) && h.decay_s > 0;
    BeatTrack t;
    if (ok) {
        t.beats.resize(h.count);
        t.strength.resize(h.count);
        ok = std::fread(t.beats.data(), sizeof(double), h.count, f) == h.count &&
             std::fread(t.strength.data(), sizeof(float), h.count, f) == h.count && std::fgetc(f) == EOF;
    }
    std::fclose(f);
    for (std::size_t i = 0; ok && i < t.beats.size(); ++i)
        ok = std::isfinite(t.beats[i]) && (i == 0 || t.beats[i] > t.beats[i - 1]) && t.strength[i] >= 0 && t.strength[i] <= 1;
    if (!ok) return false;
    t.duration_s = h.duration_s;
    t.bpm = h.bpm;
    t.backbeat = h.backbeat;
    t.decay_s = h.decay_s;
    *track = std::move(t);
    return true;
}

bool store_cached_beats(const std::string& dir, std::uint64_t fingerprint, const BeatTrack& t) {
    if (dir.empty() || !make_dirs(dir)) return false;
    Header h;
    std::memcpy(h.magic, kMagic, 8);
    h.version = kAnalysisVersion;
    h.count = std::uint32_t(t.beats.size());
    h.fingerprint = fingerprint;
    h.duration_s = t.duration_s;
    h.bpm = t.bpm;
    h.backbeat = t.backbeat;
    h.decay_s = t.decay_s;
    const std::string path = cache_file(dir, fingerprint), tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return false;
    bool ok = std::fwrite(&h, sizeof h, 1, f) == 1 && std::fwrite(t.beats.data(), sizeof(double), t.beats.size(), f) == t.beats.size() &&
              std::fwrite(t.strength.data(), sizeof(float), t.strength.size(), f) == t.strength.size();
    ok = std::fclose(f) == 0 && ok && std::rename(tmp.c_str(), path.c_str()) == 0;
    if (!ok) std::remove(tmp.c_str());
    return ok;
}

} // namespace tribbles::audio
