#include "demo/tunables.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <variant>

#include "core/printable.h"

namespace tribbles {

TunableTable<BenchTunables> bench_tunable_table() {
    using T = BenchTunables;
    return {
        {&T::physics, "bench.physics", 0, 1, {1, 1, 1},
         "--bench also runs the physics benchmark (step cost, time-step error): about a minute"},
        {&T::music,   "bench.music",   0, 1, {1, 1, 1},
         "--bench also runs the music benchmark (beat accuracy, analysis time): about a minute"},
        {&T::scored_frames, "bench.scored_frames", 1, 100000, {20, 20, 20},
         "--bench scores at most this many of its frames, evenly spread, against the reference (the rest are timed only)"},
    };
}

template <class G>
void Settings::add_table(const char* group, G Tunables::*part, const TunableTable<G>& table) {
    for (const TunableField<G>& f : table) {
        if (find(f.name)) throw std::logic_error(std::string("tunable registered twice: ") + f.name);
        const auto* field = std::visit([&](auto m) { return (const char*)&((values_.*part).*m); }, f.member);
        const std::size_t offset = std::size_t(field - (const char*)&values_);
        entries_.push_back({f.desc(), group, false, offset, [part, f](const Tunables& t) { return f.read(t.*part); },
                            [part, f](Tunables& t, double v) { f.write(t.*part, v); }});
    }
}

Settings::Settings() {
    add_table("fur", &Tunables::fur, fur_tunable_table());
    add_table("shadow", &Tunables::shadow, shadow_tunable_table());
    add_table("light", &Tunables::light, light_tunable_table());
    add_table("render", &Tunables::render, render_tunable_table());
    add_table("physics", &Tunables::physics, physics_tunable_table());
    add_table("camera", &Tunables::camera, camera_tunable_table());
    add_table("music", &Tunables::music, audio::music_tunable_table());
    add_table("gl", &Tunables::gl, gl_tunable_table());
    add_table("bench", &Tunables::bench, bench_tunable_table());
    add_table("auto", &Tunables::auto_quality, auto_tunable_table());
}

void Settings::apply_quality(Quality q) {
    quality_ = q;
    for (const Entry& e : entries_)
        if (!e.explicitly_set) e.write(values_, e.desc.by_quality[int(q)]);
}

const Settings::Entry* Settings::find(std::string_view name) const {
    for (const Entry& e : entries_)
        if (name == e.desc.name) return &e;
    return nullptr;
}

const Settings::Entry* Settings::entry_of(const void* member) const {
    for (const Entry& e : entries_)
        if ((const char*)member == (const char*)&values_ + e.offset) return &e;
    return nullptr;
}

void Settings::override_value(const Entry& e, double value) {
    if (std::isnan(value)) return;
    value = std::fmin(std::fmax(value, e.desc.min), e.desc.max);
    if (e.desc.kind != TunableKind::Float) value = std::round(value);
    e.write(values_, value);
}

void Settings::override_value(std::string_view name, double value) {
    const Entry* e = find(name);
    if (!e) throw std::logic_error("unknown tunable: " + std::string(name));
    override_value(*e, value);
}

void Settings::pin_value(std::string_view name, double value) {
    override_value(name, value);
    if (!std::isnan(value)) const_cast<Entry*>(find(name))->explicitly_set = true;
}

bool Settings::set(std::string_view name, std::string_view text, std::string* error) {
    Entry* e = const_cast<Entry*>(find(name));
    if (!e) {
        *error = "unknown setting '" + printable(name) + "' (--list-settings shows them all)";
        return false;
    }
    const TunableDesc& d = e->desc;
    double v = 0;
    if (!parse_tunable_value(text, d.kind, &v)) {
        const char* want = d.kind == TunableKind::Bool ? "0 or 1" : d.kind == TunableKind::Int ? "an integer" : "a number";
        *error = "setting " + std::string(name) + ": '" + printable(text) + "' is not " + want;
        return false;
    }
    if (v < d.min || v > d.max) {
        *error = "setting " + std::string(name) + "=" + printable(text) + " is out of range [" +
                 format_tunable_value(d.kind, d.min) + ", " + format_tunable_value(d.kind, d.max) + "]";
        return false;
    }
    e->write(values_, v);
    e->explicitly_set = true;
    return true;
}

bool Settings::set_assignment(std::string_view assignment, std::string* error) {
    const size_t eq = assignment.find('=');
    if (eq == std::string_view::npos || eq == 0) {
        *error = "--set expects NAME=VALUE, got '" + printable(assignment) + "'";
        return false;
    }
    return set(assignment.substr(0, eq), assignment.substr(eq + 1), error);
}

std::string Settings::describe() const {
    std::ostringstream s;
    for (const Entry& e : entries_) {
        const TunableDesc& d = e.desc;
        s << d.name << " = " << format_tunable_value(d.kind, value(e)) << "  (" << tunable_kind_name(d.kind) << " "
          << format_tunable_value(d.kind, d.min) << ".." << format_tunable_value(d.kind, d.max) << "; presets";
        for (int q = 0; q < kQualityCount; ++q)
            s << ' ' << quality_name(Quality(q)) << '=' << format_tunable_value(d.kind, d.by_quality[q]);
        s << ")\n    " << d.help << '\n';
    }
    return s.str();
}

Tunables tunables_at(Quality q) {
    Settings s;
    s.apply_quality(q);
    return s.values();
}

} // namespace tribbles
