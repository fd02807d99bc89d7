// What a tunable is, independent of which subsystem owns it. A subsystem
// keeps its knobs in a plain struct whose member defaults are the `high`
// preset (written once, there), and beside it one table: for each member its
// name, range, the other presets' values and what it trades. The registry
// (demo/tunables.h) walks those tables for --set, --list-settings, the
// presets and the benchmark rows; code reads the struct members directly.
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace tribbles {

enum class Quality { Low, Medium, High, Reference };
constexpr int kQualityCount = 4;
const char* quality_name(Quality q);
bool parse_quality(std::string_view text, Quality* out);

enum class TunableKind { Bool, Int, Float };
const char* tunable_kind_name(TunableKind kind);

// One tunable as the registry shows it.
struct TunableDesc {
    const char* name;         // "subsystem.knob"
    TunableKind kind;
    double min, max;          // inclusive range
    std::array<double, kQualityCount> by_quality; // low, medium, high, reference
    const char* help;         // what it trades
};

// The presets other than `high` (which is the member's default).
struct OtherPresets {
    double low, medium, reference;
};

// GCC inlines every alternative of the visits below and then warns about
// reading, say, a double out of a two-bool struct on a path the variant's
// index never takes; the member pointer's type always matches its member.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

// One row of a subsystem's table: a member of T and how it is shown.
template <class T>
struct TunableField {
    using Member = std::variant<bool T::*, int T::*, float T::*, double T::*>;
    Member member;
    const char* name;
    double min, max;
    OtherPresets presets;
    const char* help;

    TunableKind kind() const {
        if (std::holds_alternative<bool T::*>(member)) return TunableKind::Bool;
        if (std::holds_alternative<int T::*>(member)) return TunableKind::Int;
        return TunableKind::Float;
    }
    double read(const T& t) const {
        return std::visit([&](auto m) { return double(t.*m); }, member);
    }
    // `value` is already range-checked and rounded for its kind.
    void write(T& t, double value) const {
        std::visit([&](auto m) { t.*m = static_cast<std::decay_t<decltype(t.*m)>>(value); }, member);
    }
    TunableDesc desc() const {
        const double high = read(T{});
        return {name, kind(), min, max, {presets.low, presets.medium, high, presets.reference}, help};
    }
};

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// A subsystem's table: a function `x_tunable_table()` that returns its rows,
// by value or (shadow, render, auto) as a static table by reference. The
// registry copies each row once when it is built.
template <class T>
using TunableTable = std::vector<TunableField<T>>;

// Parses `text` as a value of `kind` (bools: 0/1, on/off, true/false);
// false when it is not one. The range is not checked here.
bool parse_tunable_value(std::string_view text, TunableKind kind, double* out);
// Formats a value the way the registry prints it (integers without decimals).
std::string format_tunable_value(TunableKind kind, double value);

} // namespace tribbles
