#include "demo/options.h"

#include "core/printable.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>

namespace tribbles {

namespace {

// Digits only: no sign, no spaces, no hex, no overflow.
bool parse_unsigned(const std::string& s, std::uint64_t max, std::uint64_t* out) {
    if (s.empty() || s.size() > 20) return false;
    std::uint64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
        const std::uint64_t digit = std::uint64_t(c - '0');
        if (v > (UINT64_MAX - digit) / 10) return false;
        v = v * 10 + digit;
    }
    if (v > max) return false;
    *out = v;
    return true;
}

bool parse_size(const std::string& s, int* w, int* h) {
    const std::size_t x = s.find('x');
    std::uint64_t a = 0, b = 0;
    if (x == std::string::npos || !parse_unsigned(s.substr(0, x), kMaxSize, &a) ||
        !parse_unsigned(s.substr(x + 1), kMaxSize, &b) || a == 0 || b == 0)
        return false;
    *w = int(a);
    *h = int(b);
    return true;
}

bool parse_fps(const std::string& s, double* out) {
    if (s.empty() || !(std::isdigit((unsigned char)s[0]))) return false;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (*end != '\0' || errno == ERANGE || !std::isfinite(v) || v < 1.0 || v > 1000.0) return false;
    *out = v;
    return true;
}

} // namespace

bool parse_options(int argc, const char* const* argv, Options* o, std::string* error) {
    using Handler = std::function<bool(const std::string&)>;
    // Flags that take a value, with their parsers and the message for a bad value.
    struct ValueFlag {
        Handler parse;
        const char* expected;
    };
    std::uint64_t u = 0;
    const std::map<std::string, ValueFlag> value_flags = {
        {"--frames", {[&](const std::string& v) { return parse_unsigned(v, kMaxFrames, &u) && u > 0 && (o->frames = u, true); },
                      "a whole number of frames from 1 to 1000000000"}},
        {"--fps", {[&](const std::string& v) { return parse_fps(v, &o->fps); }, "a frame rate from 1 to 1000"}},
        {"--size", {[&](const std::string& v) { return (o->size_given = parse_size(v, &o->width, &o->height)); },
                    "WIDTHxHEIGHT, each from 1 to 8192, like 1280x720"}},
        {"--seed", {[&](const std::string& v) { return parse_unsigned(v, UINT64_MAX, &o->seed); },
                    "a whole number from 0 to 18446744073709551615"}},
        {"--tribbles", {[&](const std::string& v) { return parse_unsigned(v, kMaxTribbles, &u) && (o->tribbles = int(u), true); },
                        "a count from 0 to 5000"}},
        {"--quality", {[&](const std::string& v) {
                           o->quality_given = true;
                           o->quality_auto = v == "auto";
                           return o->quality_auto || parse_quality(v, &o->quality);
                       },
                       "auto, low, medium, high or reference"}},
        {"--set", {[&](const std::string& v) { return !v.empty() && (o->assignments.push_back(v), true); }, "NAME=VALUE"}},
        {"--music", {[&](const std::string& v) { return !v.empty() && (o->music = v, true); }, "a path to an OGG file"}},
        {"--camera", {[&](const std::string& v) {
                          for (CameraMode m : {CameraMode::Free, CameraMode::Flight, CameraMode::Follow})
                              if (v == camera_mode_name(m)) return o->camera = m, true;
                          return false;
                      },
                      "free, flight or follow"}},
        {"--screenshot", {[&](const std::string& v) { return !v.empty() && (o->screenshot = v, true); }, "a PNG path"}},
        {"--record", {[&](const std::string& v) { return !v.empty() && (o->record_path = v, true); },
                      "a directory or a video file (.mp4, .mkv, .webm)"}},
        {"--stats", {[&](const std::string& v) { return !v.empty() && (o->stats_path = v, true); }, "a JSON path"}},
        {"--beats", {[&](const std::string& v) { return !v.empty() && (o->beats_path = v, true); }, "a path to an OGG file"}},
        {"--headless", {[&](const std::string& v) {  // --headless=API; plain --headless is OSMesa
                            for (HeadlessApi a : {HeadlessApi::OsMesa, HeadlessApi::Egl})
                                if (v == headless_api_name(a)) return o->headless = true, o->headless_api = a, true;
                            return false;
                        },
                        "osmesa or egl"}},
        {"--out", {[&](const std::string& v) { return !v.empty() && (o->bench_out = v, true); }, "a directory"}},
    };
    const std::map<std::string, bool*> switches = {
        {"--help", &o->help},           {"-h", &o->help},
        {"--version", &o->version},     {"--headless", &o->headless},
        {"--no-music", &o->no_music},   {"--fullscreen", &o->fullscreen},
        {"--list-settings", &o->list_settings}, {"--bench", &o->bench},
    };
    bool out_given = false;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i], value;
        bool inline_value = false;
        if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) { // --size=320x180
            value = arg.substr(arg.find('=') + 1);
            arg = arg.substr(0, arg.find('='));
            inline_value = true;
        }
        if (auto s = switches.find(arg); s != switches.end() && !inline_value) {
            *s->second = true;
            continue;
        }
        const auto f = value_flags.find(arg);
        if (f == value_flags.end()) {
            *error = "unknown option '" + printable(argv[i]) + "' (try --help)";
            return false;
        }
        if (!inline_value) {
            if (i + 1 >= argc) {
                *error = arg + " needs a value: " + f->second.expected;
                return false;
            }
            value = argv[++i];
        }
        if (!f->second.parse(value)) {
            *error = arg + ": '" + printable(value) + "' is not " + f->second.expected;
            return false;
        }
        out_given |= arg == "--out";
    }
    if (!o->music.empty() && o->no_music) {
        *error = "--music and --no-music contradict each other";
        return false;
    }
    if (!o->record_path.empty() && o->bench) {
        *error = "--record does not apply to --bench (the benchmark renders its own frames)";
        return false;
    }
    if (out_given && !o->bench) {
        *error = "--out only applies to --bench";
        return false;
    }
    return true;
}

std::string usage_text() {
    return R"(Usage: tribbles [options]

Furry balls bouncing to music: shell fur, shadow maps, normal maps, Bullet.

  --help, -h             this text
  --version              version and build
  --headless[=API]       render offscreen: osmesa (the default; no display, no GPU) or
                         egl (EGL without a window: a GPU where there is one)
  --frames N             stop after N frames (default: run until Esc)
  --fps F                headless virtual-clock frame rate, 1..1000 (default 60)
  --size WxH             framebuffer size, each side 1..8192 (default 1280x720)
  --seed N               scene seed, 0..2^64-1 (default 1)
  --tribbles N           jumping tribbles, 0..5000 (default 24), besides the scripted one
  --quality Q            auto | low | medium | high | reference (default: auto in a
                         window, high headless; auto holds auto.fps by moving the
                         render scale and the preset)
  --set NAME=VALUE       set one tunable (repeatable; wins over --quality)
  --list-settings        list every tunable with its default, range and presets
  --music PATH           play this OGG Vorbis file
  --no-music             run silent on the demo clock
  --camera MODE          free | flight | follow (default free)
  --fullscreen           start fullscreen
  --screenshot PATH      write a PNG of the last frame
  --record DIR|FILE      DIR: a PNG of every frame; FILE.mp4/.mkv (H.264 + AAC) or
                         FILE.webm (VP9 + Opus): a video at --fps with the music
                         (progress on stderr on a terminal)
  --stats PATH           write a JSON summary at exit (also on Esc, close, SIGINT/SIGTERM)
  --beats PATH           print the beat times detected in an OGG file and exit
  --bench [--out DIR]    run the run-time-against-error benchmark (default DIR: bench;
                         with --size default 640x360, --frames default 120)

Keys: Esc quit, W/A/S/D move, Q up, E down, mouse look, Shift faster,
F9 start / stop recording a video (H or F1: every key).
Exit status: 0 success, 1 runtime failure, 2 bad command line.
)";
}

bool auto_quality_on(const Options& o) { return o.quality_auto || (!o.quality_given && !o.headless && !o.bench); }

} // namespace tribbles
