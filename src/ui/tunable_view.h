// The tweak panel's one window onto the tunables: a flat list of rows (name,
// group, kind, range, help, value, the preset's value) and the few ways to
// change them. Only tunable_view.cpp knows how the registry stores them, so
// a new registry means re-pointing that one file. It also says how a change
// reaches the running demo (TunableEffect), since that depends on who reads
// the value when.
#pragma once
#include <string>
#include <vector>

#include "demo/tunables.h"

namespace tribbles {

enum class TunableEffect {
    Live,     // read every frame: the next frame shows it
    Renderer, // read when the renderer is built: the app rebuilds it (shaders recompile)
    World,    // read by the light path and the camera rig: the app hands it on at once
    Restart,  // read once at start-up (physics world, music, window, benchmark): --set it and restart
};
const char* tunable_effect_note(TunableEffect e); // one line for the tooltip

struct TunableRow {
    std::string name;  // "fur.shells"
    std::string group; // "fur": the part before the first dot
    TunableKind kind;
    double min, max;
    double value;
    double preset;     // the value of the current quality preset
    const char* help;
    TunableEffect effect;
};

class TunableView {
public:
    explicit TunableView(Settings* settings);

    const std::vector<TunableRow>& rows() const { return rows_; }
    // Sets row i (clamped to its range, whole numbers for int and bool) and
    // returns what the change needs; Live when nothing changed.
    TunableEffect set(int i, double value);
    Quality quality() const;
    // Switches to preset q: every tunable takes its value, --set ones too.
    void set_quality(Quality q);
    // Every tunable back to the current preset's value.
    void reset_to_preset() { set_quality(quality()); }
    // What the changes since the last call need redone (Live and Restart
    // rows need nothing: the first is read anyway, the second never again).
    struct Pending {
        bool renderer = false, world = false;
    };
    Pending take_pending();
    void refresh(); // rows_ from the registry (after a change made elsewhere: --quality auto)

private:
    Settings* settings_;
    std::vector<TunableRow> rows_;
    Pending pending_;
};

// Whose reading of `name` decides when a change takes effect.
TunableEffect tunable_effect(const std::string& name);

} // namespace tribbles
