#include "core/json_writer.h"

#include <cmath>
#include <cstdio>

namespace tribbles {

std::string json_escape(std::string_view s) {
    std::string r = "\"";
    for (unsigned char c : s) {
        switch (c) {
        case '"': r += "\\\""; break;
        case '\\': r += "\\\\"; break;
        case '\n': r += "\\n"; break;
        case '\t': r += "\\t"; break;
        case '\r': r += "\\r"; break;
        default:
            if (c < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                r += buf;
            } else {
                r += char(c);
            }
        }
    }
    return r + "\"";
}

void JsonWriter::key(std::string_view k) {
    if (!first_.empty()) {
        if (!first_.back()) out_ += k.empty() ? ", " : ",";
        first_.back() = false;
        if (!k.empty()) { // object members one a line; array elements inline
            out_ += '\n';
            out_.append(first_.size() * 2, ' ');
        }
    }
    if (!k.empty()) {
        out_ += json_escape(k);
        out_ += ": ";
    }
}

void JsonWriter::raw(std::string_view k, std::string_view text) {
    key(k);
    out_ += text;
}

JsonWriter& JsonWriter::begin_object(std::string_view k) {
    raw(k, "{");
    first_.push_back(true);
    return *this;
}

JsonWriter& JsonWriter::end_object() {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) {
        out_ += '\n';
        out_.append(first_.size() * 2, ' ');
    }
    out_ += '}';
    if (first_.empty()) out_ += '\n';
    return *this;
}

JsonWriter& JsonWriter::begin_array(std::string_view k) {
    raw(k, "[");
    first_.push_back(true);
    return *this;
}

JsonWriter& JsonWriter::end_array() {
    first_.pop_back();
    out_ += ']';
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, double v) {
    if (!std::isfinite(v)) return null(k);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    raw(k, buf);
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, long long v) {
    raw(k, std::to_string(v));
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, unsigned long long v) {
    raw(k, std::to_string(v));
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, std::string_view v) {
    raw(k, json_escape(v));
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view k, bool v) {
    raw(k, v ? "true" : "false");
    return *this;
}

JsonWriter& JsonWriter::null(std::string_view k) {
    raw(k, "null");
    return *this;
}

} // namespace tribbles
