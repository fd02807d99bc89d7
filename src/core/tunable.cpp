#include "core/tunable.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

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

const char* tunable_kind_name(TunableKind kind) {
    return kind == TunableKind::Bool ? "bool" : kind == TunableKind::Int ? "int" : "float";
}

std::string format_tunable_value(TunableKind kind, double value) {
    std::ostringstream s;
    if (kind == TunableKind::Float) s << value;
    else s << (long long)value;
    return s.str();
}

bool parse_tunable_value(std::string_view text, TunableKind kind, double* out) {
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

} // namespace tribbles
