// The command line (docs/design.md, `tribbles --help`), parsed and validated in one place. Parsing is
// pure (no I/O) so every bad value is unit-tested; main() decides what to do.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera_mode.h"
#include "core/tunable.h"
#include "platform/platform.h"

namespace tribbles {

struct Options {
    bool help = false, version = false, list_settings = false;
    bool headless = false;
    HeadlessApi headless_api = HeadlessApi::OsMesa; // --headless=osmesa|egl
    std::optional<std::uint64_t> frames; // stop after N frames; unset: until quit
    double fps = 60.0;                   // virtual clock rate (headless)
    int width = 1280, height = 720;
    bool size_given = false;
    std::uint64_t seed = 1;
    int tribbles = 24;
    Quality quality = Quality::High;  // the preset (with auto: the one it starts from)
    bool quality_given = false;       // --quality on the command line
    bool quality_auto = false;        // --quality auto
    std::vector<std::string> assignments; // --set NAME=VALUE, in order
    std::string music;                    // empty: the default track
    bool no_music = false;
    CameraMode camera = CameraMode::Free;
    bool fullscreen = false;
    std::string screenshot, stats_path, beats_path;
    std::string record_path; // --record: a folder (PNG per frame) or a video file (.mp4 .mkv .webm)
    bool bench = false;
    std::string bench_out = "bench";
};

// Limits the parser enforces (also printed by --help).
constexpr int kMaxSize = 8192;
constexpr int kMaxTribbles = 5000;
constexpr std::uint64_t kMaxFrames = 1000000000ull;

// Returns false with one line in *error on any bad flag or value.
bool parse_options(int argc, const char* const* argv, Options* out, std::string* error);

std::string usage_text();

// --quality auto is on: asked for, or a window without an explicit --quality
// (headless runs and the benchmark stay on their fixed preset).
bool auto_quality_on(const Options& o);

} // namespace tribbles
