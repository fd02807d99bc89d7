// Every tunable of the demo, as typed values and as one walkable registry.
//
// Typed: `Tunables` holds each subsystem's own struct of knobs (defaults are
// the `high` preset, written once in that struct); code reads members, so a
// misspelt knob does not compile. Walkable: `Settings` lists every knob from
// the subsystems' tables (name, kind, range, presets, help, the struct it
// lives in) and reads and writes it as a double. `--set`, `--list-settings`,
// `--quality`, a tweak panel and the benchmark rows all go through it; an
// unknown name is an error there and nowhere else.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "audio/music.h"
#include "camera/camera_rig.h"
#include "core/tunable.h"
#include "demo/auto_tunables.h"
#include "fur/fur_tunables.h"
#include "gfx/gl_debug.h"
#include "light/light_path.h"
#include "physics/physics_config.h"
#include "render/render_tunables.h"

namespace tribbles {

// What `--bench` runs besides the render rows (bench.*).
struct BenchTunables {
    bool physics = true; // bench.physics: the physics benchmark, about a minute
    bool music = true;   // bench.music: the music benchmark, about a minute
    int scored_frames = 20; // bench.scored_frames: frames scored against the reference (bench/render_bench.h)
};
TunableTable<BenchTunables> bench_tunable_table();

// Every knob, grouped by the subsystem that owns it.
struct Tunables {
    FurTunables fur;
    ShadowTunables shadow;
    LightPathDesc light;
    RenderTunables render;
    PhysicsTunables physics;
    CameraTunables camera;
    audio::MusicTunables music;
    GlTunables gl;
    BenchTunables bench;
    AutoTunables auto_quality; // auto.*, render.scale
};

class Settings {
public:
    // One knob as the registry shows it.
    struct Entry {
        TunableDesc desc;
        const char* group;            // the struct it lives in: "fur", "shadow", ...
        bool explicitly_set = false;  // by set(): survives apply_quality()
        std::size_t offset;           // of its member within Tunables (entry_of)
        std::function<double(const Tunables&)> read;
        std::function<void(Tunables&, double)> write;
    };

    // Every table registered, every value at the `high` preset.
    Settings();

    // The typed values. Edits through the non-const one are overwritten by a
    // later apply_quality(); set() and override_value() are range-checked.
    const Tunables& values() const { return values_; }
    Tunables& values() { return values_; }

    // Sets every value not given explicitly by set() to the preset's value.
    void apply_quality(Quality q);
    Quality quality() const { return quality_; }

    // Parses and range-checks `text` for `name`; on failure returns false and
    // writes one line into *error. A value set here survives apply_quality().
    bool set(std::string_view name, std::string_view text, std::string* error);
    // Same, from a "NAME=VALUE" argument.
    bool set_assignment(std::string_view assignment, std::string* error);

    // The walkable view, in table order (grouped by subsystem).
    const std::vector<Entry>& entries() const { return entries_; }
    const Entry* find(std::string_view name) const; // nullptr when unknown
    // The entry of the knob stored at `member`, a member of values() (say
    // &values().auto_quality.scale): a lookup the compiler checks, for code
    // that needs the registry's view of a knob. nullptr when none is there.
    const Entry* entry_of(const void* member) const;
    double value(const Entry& e) const { return e.read(values_); }
    // Changes a value from code (tweak panel); clamped to range, rounded for
    // bool and int, NaN ignored. The name form throws std::logic_error for an
    // unknown name.
    void override_value(const Entry& e, double value);
    void override_value(std::string_view name, double value);
    // The same, and the value then survives apply_quality() like a --set one
    // (a knob moved in the tweak panel holds while auto steps the preset).
    void pin_value(std::string_view name, double value);

    // The text `--list-settings` prints: one entry per tunable.
    std::string describe() const;

private:
    template <class G>
    void add_table(const char* group, G Tunables::*part, const TunableTable<G>& table);

    Tunables values_;
    std::vector<Entry> entries_;
    Quality quality_ = Quality::High;
};

// The tunables at a preset, as a plain value (what a benchmark row starts from).
Tunables tunables_at(Quality q);

} // namespace tribbles
