// The registry of named tunables: every knob that trades speed against image
// error has a name, a kind, a range, a value per quality preset and a one-line
// description. `--set NAME=VALUE` and `--list-settings` work on this registry;
// subsystems read their values at init (and may re-read them per frame).
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace tribbles {

enum class Quality { Low, Medium, High, Reference };
constexpr int kQualityCount = 4;
const char* quality_name(Quality q);
bool parse_quality(std::string_view text, Quality* out);

enum class TunableKind { Bool, Int, Float };

struct TunableDesc {
    const char* name;         // "subsystem.knob"
    TunableKind kind;
    double min, max;          // inclusive range
    std::array<double, kQualityCount> by_quality; // low, medium, high, reference
    const char* help;         // what it trades
};

class Settings {
public:
    // Registers a tunable; its value starts at the `high` preset.
    void add(const TunableDesc& desc);

    // Sets every value not given explicitly by set() to the preset's value.
    void apply_quality(Quality q);
    Quality quality() const { return quality_; }

    // Parses and range-checks `text` for `name`; on failure returns false and
    // writes one line into *error. A value set here survives apply_quality().
    bool set(std::string_view name, std::string_view text, std::string* error);
    // Same, from a "NAME=VALUE" argument.
    bool set_assignment(std::string_view assignment, std::string* error);

    bool has(std::string_view name) const;
    // Looking up a name that was never registered is a programming error:
    // it throws std::logic_error so a typo fails the first test that runs it.
    double get(std::string_view name) const;
    int get_int(std::string_view name) const { return int(get(name)); }
    bool get_bool(std::string_view name) const { return get(name) != 0.0; }
    float get_float(std::string_view name) const { return float(get(name)); }
    // Changes a value from code (tweak panel, benchmark rows); clamped to range.
    void override_value(std::string_view name, double value);

    // The text `--list-settings` prints: one line per tunable.
    std::string describe() const;

    struct Entry {
        TunableDesc desc;
        double value;
        bool explicitly_set;
    };
    const std::vector<Entry>& entries() const { return entries_; }

private:
    const Entry* find(std::string_view name) const;
    Entry* find(std::string_view name);

    std::vector<Entry> entries_;
    Quality quality_ = Quality::High;
};

// Formats a value the way the registry prints it (integers without decimals).
std::string format_tunable_value(TunableKind kind, double value);

} // namespace tribbles
