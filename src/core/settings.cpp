#include "core/settings.h"

#include "core/printable.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace tribbles {

const char* quality_name(Quality q) {
    switch (q) {
    case Quality::Low: return "low";
    case Quality::Medium: return "medium";
    case Quality::High: return "high";
    case Quality::Reference: return "reference";
    }
    return "high";
}

bool parse_quality(std::string_view text, Quality* out) {
    for (int i = 0; i < kQualityCount; ++i) {
        if (text == quality_name(Quality(i))) {
            *out = Quality(i);
            return true;
        }
    }
    return false;
}

std::string format_tunable_value(TunableKind kind, double value) {
    std::ostringstream s;
    if (kind == TunableKind::Float) s << value;
    else s << (long long)value;
    return s.str();
}

void Settings::add(const TunableDesc& desc) {
    if (find(desc.name)) throw std::logic_error(std::string("tunable registered twice: ") + desc.name);
    entries_.push_back({desc, desc.by_quality[int(quality_)], false});
}

void Settings::apply_quality(Quality q) {
    quality_ = q;
    for (Entry& e : entries_)
        if (!e.explicitly_set) e.value = e.desc.by_quality[int(q)];
}

const Settings::Entry* Settings::find(std::string_view name) const {
    for (const Entry& e : entries_)
        if (name == e.desc.name) return &e;
    return nullptr;
}

Settings::Entry* Settings::find(std::string_view name) {
    return const_cast<Entry*>(static_cast<const Settings*>(this)->find(name));
}

bool Settings::has(std::string_view name) const { return find(name) != nullptr; }

double Settings::get(std::string_view name) const {
    const Entry* e = find(name);
    if (!e) throw std::logic_error("unknown tunable: " + std::string(name));
    return e->value;
}

void Settings::override_value(std::string_view name, double value) {
    Entry* e = find(name);
    if (!e) throw std::logic_error("unknown tunable: " + std::string(name));
    if (std::isnan(value)) return;
    e->value = std::fmin(std::fmax(value, e->desc.min), e->desc.max);
    if (e->desc.kind != TunableKind::Float) e->value = std::round(e->value);
}

static bool parse_number(std::string_view text, TunableKind kind, double* out) {
    if (kind == TunableKind::Bool) {
        if (text == "1" || text == "on" || text == "true") { *out = 1; return true; }
        if (text == "0" || text == "off" || text == "false") { *out = 0; return true; }
        return false;
    }
    const std::string s(text);
    if (s.empty() || std::isspace((unsigned char)s[0])) return false;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return false;
    if (kind == TunableKind::Int && v != std::floor(v)) return false;
    *out = v;
    return true;
}

bool Settings::set(std::string_view name, std::string_view text, std::string* error) {
    Entry* e = find(name);
    if (!e) {
        *error = "unknown setting '" + printable(name) + "' (--list-settings shows them all)";
        return false;
    }
    const TunableDesc& d = e->desc;
    double v = 0;
    if (!parse_number(text, d.kind, &v)) {
        const char* want = d.kind == TunableKind::Bool ? "0 or 1" : d.kind == TunableKind::Int ? "an integer" : "a number";
        *error = "setting " + std::string(name) + ": '" + printable(text) + "' is not " + want;
        return false;
    }
    if (v < d.min || v > d.max) {
        *error = "setting " + std::string(name) + "=" + printable(text) + " is out of range [" +
                 format_tunable_value(d.kind, d.min) + ", " + format_tunable_value(d.kind, d.max) + "]";
        return false;
    }
    e->value = v;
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
        const char* kind = d.kind == TunableKind::Bool ? "bool" : d.kind == TunableKind::Int ? "int" : "float";
        s << d.name << " = " << format_tunable_value(d.kind, e.value) << "  (" << kind << " "
          << format_tunable_value(d.kind, d.min) << ".." << format_tunable_value(d.kind, d.max) << "; presets";
        for (int q = 0; q < kQualityCount; ++q)
            s << ' ' << quality_name(Quality(q)) << '=' << format_tunable_value(d.kind, d.by_quality[q]);
        s << ")\n    " << d.help << '\n';
    }
    return s.str();
}

} // namespace tribbles
